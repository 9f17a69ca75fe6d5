run:
  steps: 6160200
  cycles: 100
  wall_time_s: 635.728145596
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.05
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8420630261387684
steady:
  first_cycle: 2
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 134.50425205379173, stderr: 0.023592002639680344}
  zeta: {value: 0.15248557192630474, stderr: 9.275463383015901e-05}
  M_R_kPa: {value: 161.40510246455008, stderr: 0.02831040316761641}
permanent:
  strain_rate: {value: 1.8047232806665894e-09, stderr: 6.139498619303651e-09}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 5.847937061062858, stderr: 19.630621036233272}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: shakedown
  note: strain rate 1.80472e-09 +- 6.1395e-09 per cycle over cycles 68-100 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.012765273924159853, stderr: 3.069180311951148e-05}
  B_U: {value: 0.01627210341658546, stderr: 3.0694063556636436e-05}
  M_R_fit: {value: 134.7910462472019, stderr: 0.008367956233341842}
  A_H_fit: 6.049453612655275e-07
  A_H_paper_eq20: 7.561817015819093e-07
  A_H_loop: 6.079663790765746e-07
  A_H_loop_stderr: 7.007647814161653e-10
  n_points: 9999
  r2: 0.9999615438288638
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 2, last_cycle: 100, cycles: 99}
  M_R_eq14: 134.5326561420833
  fixed_M_R:
    B_L: {value: 0.0127649445175492, stderr: 3.212602801795323e-05}
    B_U: {value: 0.01627111908201695, stderr: 3.21283787577652e-05}
    M_R: 134.5326561420833
    A_H_fit: 6.049179916576281e-07
    A_H_paper_eq20: 7.561474895720352e-07
    n_points: 9999
    r2: 0.9999578615264889
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0018850878675381805
  sigma1_error_max: 0.001677179275592744
  sigma1_rms_error_max: 0.00036901506296197503
energy:
  A_H_loop: {value: 6.067652080800228e-07, stderr: 6.46412547790617e-10}
  dissipated_energy_steady: 3.5758553749618107e-07
stages:
  - "compression: equilibrium: E_kin/E_el = 2.59099e-05, wall stress errors 0.000350873, 0.000779336, unbalanced force 0.00199179"
  - "cyclic: cycles done"
warnings: []
