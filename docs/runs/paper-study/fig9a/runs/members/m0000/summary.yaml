run:
  steps: 60446400
  cycles: 1000
  wall_time_s: 847.157688551
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 0.16
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 160
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8208145553912283
steady:
  first_cycle: 23
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 342.1434439752699, stderr: 0.22733517322108754}
  zeta: {value: 0.28788529060194884, stderr: 0.0002737934108318181}
  M_R_kPa: {value: 54.74295103604319, stderr: 0.03637362771537401}
permanent:
  strain_rate: {value: 1.409031658599713e-08, stderr: 4.820560605085661e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 1.2032989743956444, stderr: 0.8146127034921063}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.40903e-08 +- 4.82056e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.007589486340181975, stderr: 5.488415976584163e-06}
  B_U: {value: 0.008720460768423114, stderr: 5.485056061208222e-06}
  M_R_fit: {value: 359.411191713472, stderr: 0.042287223681554756}
  A_H_fit: 2.1746596144806786e-05
  A_H_paper_eq20: 2.7183245181008485e-05
  A_H_loop: 2.21194822190362e-05
  A_H_loop_stderr: 4.905841997090278e-08
  n_points: 98777
  r2: 0.9987199821492673
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 23, last_cycle: 1000, cycles: 978}
  M_R_eq14: 341.7152390547788
  fixed_M_R:
    B_L: {value: 0.00757493377549564, stderr: 9.444463142870988e-06}
    B_U: {value: 0.008699069456533873, stderr: 9.43848214486845e-06}
    M_R: 341.7152390547788
    A_H_fit: 2.1698670976039356e-05
    A_H_paper_eq20: 2.7123338720049192e-05
    n_points: 98777
    r2: 0.9962094982904487
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0003282422766173687
  sigma1_error_max: 0.05189306585147291
  sigma1_rms_error_max: 0.010023174111976289
energy:
  A_H_loop: {value: 2.213241360107576e-05, stderr: 4.9105104883517385e-08}
  dissipated_energy_steady: 1.185582070362444e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 9.72095e-05, wall stress errors 1.1559e-05, 1.84854e-05, unbalanced force 0.00182714"
  - "cyclic: cycles done"
warnings: []
