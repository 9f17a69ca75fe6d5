run:
  steps: 60118800
  cycles: 1000
  wall_time_s: 1457.908784322
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 16
  stress_unit: kPa
  P0_over_kn: 0.01
  P0_2d: 16000
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.9090375297688691
steady:
  first_cycle: 365
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 26.200541822704253, stderr: 2.2224242400470982e-05}
  zeta: {value: 0.14328889527232155, stderr: 2.3743974945505313e-06}
  M_R_kPa: {value: 419.20866916326804, stderr: 0.0003555878784075357}
permanent:
  strain_rate: {value: 3.212837834167347e-07, stderr: 5.3091168083975114e-11}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.08232710135084001, stderr: 0.028964895563515496}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: ratcheting
  note: constant strain rate 3.21284e-07 +- 5.30912e-11 per cycle over cycles 668-1000 (decay exponent -0.0823271 +- 0.0289649 over cycles 341-1000 (tolerance 0.2))
hysteresis:
  B_L: {value: 0.031110948524592688, stderr: 1.7342274232756584e-05}
  B_U: {value: 0.044393555369860435, stderr: 1.734065886173635e-05}
  M_R_fit: {value: 26.432406740210205, stderr: 0.0007324346373548696}
  A_H_fit: 0.00010067267185927086
  A_H_paper_eq20: 0.00012584083982408856
  A_H_loop: 0.00010116482453138395
  A_H_loop_stderr: 4.023137857841632e-09
  n_points: 64236
  r2: 0.9999510569027302
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 365, last_cycle: 1000, cycles: 636}
  M_R_eq14: 26.20213453260355
  fixed_M_R:
    B_L: {value: 0.03110882183934831, stderr: 2.777982858873828e-05}
    B_U: {value: 0.0443893371984521, stderr: 2.7777234903326095e-05}
    M_R: 26.20213453260355
    A_H_fit: 0.00010066421205040056
    A_H_paper_eq20: 0.00012583026506300072
    n_points: 64236
    r2: 0.9998744128225214
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.001042358504873149
  sigma1_error_max: 0.01694394163241686
  sigma1_rms_error_max: 0.006439791771352635
energy:
  A_H_loop: {value: 0.00010125610650657553, stderr: 5.162324561150473e-09}
  dissipated_energy_steady: 5.320105934515914e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 6.45514e-05, wall stress errors 0.00123144, 0.000547399, unbalanced force 0.00192633"
  - "cyclic: cycles done"
warnings: []
