run:
  steps: 60123000
  cycles: 1000
  wall_time_s: 6205.730171937
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.05
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8801546965752027
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 28
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 37.543027520628605, stderr: 0.0003980188282660731}
  zeta: {value: 0.09901029598604073, stderr: 8.634409267969985e-06}
  M_R_kPa: {value: 360.4130641980346, stderr: 0.0038209807513543016}
permanent:
  strain_rate: {value: 2.2773242297381624e-09, stderr: 1.3086061998376464e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.49457328249416865, stderr: 5.231409924222757}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 2.27732e-09 +- 1.30861e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.01796399728642549, stderr: 6.6315541311372015e-06}
  B_U: {value: 0.02753023384475371, stderr: 6.631514069392952e-06}
  M_R_fit: {value: 37.629737461670736, stderr: 0.00014181244415307776}
  A_H_fit: 9.47796481899567e-07
  A_H_paper_eq20: 1.1847456023744585e-06
  A_H_loop: 9.440933932534238e-07
  A_H_loop_stderr: 2.1910741186525777e-10
  n_points: 98273
  r2: 0.9999986046590031
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 28, last_cycle: 1000, cycles: 973}
  M_R_eq14: 37.542275706846326
  fixed_M_R:
    B_L: {value: 0.017963726362090194, stderr: 1.4662606716320084e-05}
    B_U: {value: 0.0275290565476494, stderr: 1.466251756573059e-05}
    M_R: 37.542275706846326
    A_H_fit: 9.47766310619575e-07
    A_H_paper_eq20: 1.1847078882744686e-06
    n_points: 98273
    r2: 0.9999931785529897
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.004575891191680902
  sigma1_error_max: 0.012448333973165582
  sigma1_rms_error_max: 0.005081743224185183
energy:
  A_H_loop: {value: 9.445067284000195e-07, stderr: 2.1678580310512137e-10}
  dissipated_energy_steady: 5.546326343213206e-07
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 8.26396e-05, wall stress errors 0.00139473, 0.00167766, unbalanced force 0.00197905), then at friction 0.1: equilibrium: E_kin/E_el = 6.17048e-05, wall stress errors 0.00136783, 0.00125157, unbalanced force 0.0019182"
  - "cyclic: cycles done"
warnings: []
