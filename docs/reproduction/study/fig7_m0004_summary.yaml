run:
  steps: 18155800
  cycles: 300
  wall_time_s: 1428.690184769
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.15
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8776243557239501
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 46
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 34.863032515887845, stderr: 0.0007373432443903331}
  zeta: {value: 0.1595165240659312, stderr: 1.0415847397165903e-05}
  M_R_kPa: {value: 334.6851121525233, stderr: 0.007078495146147197}
permanent:
  strain_rate: {value: 7.264992621684654e-08, stderr: 1.626471808859797e-09}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 0.10359889387893224, stderr: 0.5056067305816518}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: undetermined
  note: strain rate 7.26499e-08 +- 1.62647e-09 per cycle, but whether it is steady is not resolved (decay exponent 0.103599 +- 0.505607 over cycles 101-300 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.0309500272379247, stderr: 3.0185418232031693e-05}
  B_U: {value: 0.0463781322872109, stderr: 3.018207704853561e-05}
  M_R_fit: {value: 35.195051250129744, stderr: 0.001694066520883398}
  A_H_fit: 4.349708973288877e-05
  A_H_paper_eq20: 5.4371362166110976e-05
  A_H_loop: 4.3605591436453686e-05
  A_H_loop_stderr: 1.410161842006038e-08
  n_points: 25755
  r2: 0.9999408191977136
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 46, last_cycle: 300, cycles: 255}
  M_R_eq14: 34.86232120095674
  fixed_M_R:
    B_L: {value: 0.030946946037594108, stderr: 4.798088855650571e-05}
    B_U: {value: 0.046372511522316716, stderr: 4.797556281444054e-05}
    M_R: 34.86232120095674
    A_H_fit: 4.3492194877449826e-05
    A_H_paper_eq20: 5.4365243596812296e-05
    n_points: 25755
    r2: 0.9998504659812186
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0010513466477415983
  sigma1_error_max: 0.03962652564170832
  sigma1_rms_error_max: 0.005658373806337281
energy:
  A_H_loop: {value: 4.362991745052963e-05, stderr: 1.4138474993871625e-08}
  dissipated_energy_steady: 2.2187378650693323e-05
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 6.49117e-05, wall stress errors 0.000920562, 0.00145354, unbalanced force 0.00197159), then at friction 0.1: equilibrium: E_kin/E_el = 5.66797e-05, wall stress errors 0.000592394, 0.00111213, unbalanced force 0.00183643"
  - "cyclic: cycles done"
warnings: []
