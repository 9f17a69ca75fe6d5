run:
  steps: 60157800
  cycles: 1000
  wall_time_s: 1661.0359388119998
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 0.01
  P0_2d: 1600
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 160000
  thickness: 1
  solid_fraction_start: 0.9080823917216457
steady:
  first_cycle: 7
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 26.87068911060173, stderr: 0.00036739473910772766}
  zeta: {value: 0.14846521387970935, stderr: 9.768831490106725e-06}
  M_R_kPa: {value: 42.99310257696277, stderr: 0.0005878315825723643}
permanent:
  strain_rate: {value: 2.803342401665408e-07, stderr: 1.2980156801813805e-09}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.021882886008777004, stderr: 0.13014287038054378}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 2.80334e-07 +- 1.29802e-09 per cycle, but whether it is steady is not resolved (decay exponent 0.0218829 +- 0.130143 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.023063512217628476, stderr: 1.0863438136632792e-05}
  B_U: {value: 0.03554219143509039, stderr: 1.0861920073151327e-05}
  M_R_fit: {value: 27.057847066011657, stderr: 0.00048087551709992003}
  A_H_fit: 7.814093820362516e-05
  A_H_paper_eq20: 9.767617275453147e-05
  A_H_loop: 7.853402850969928e-05
  A_H_loop_stderr: 5.814706584990132e-09
  n_points: 100394
  r2: 0.9999684477708933
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 7, last_cycle: 1000, cycles: 994}
  M_R_eq14: 26.87285774041822
  fixed_M_R:
    B_L: {value: 0.02306191491846779, stderr: 1.7157566061564798e-05}
    B_U: {value: 0.035539101778782445, stderr: 1.7155165063246323e-05}
    M_R: 26.87285774041822
    A_H_fit: 7.8134688929667e-05
    A_H_paper_eq20: 9.766836116208376e-05
    n_points: 100394
    r2: 0.9999212933906264
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0013463375173277344
  sigma1_error_max: 0.0038184324144880932
  sigma1_rms_error_max: 0.0010801526910317802
energy:
  A_H_loop: {value: 7.856245242110919e-05, stderr: 5.007690689474033e-09}
  dissipated_energy_steady: 4.018179988990893e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 1.61712e-05, wall stress errors 0.000377139, 4.07633e-05, unbalanced force 0.00198338"
  - "cyclic: cycles done"
warnings: []
