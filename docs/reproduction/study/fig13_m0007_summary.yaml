run:
  steps: 6160200
  cycles: 100
  wall_time_s: 597.502511076
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8420630261387684
steady:
  first_cycle: 14
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 100.75351526665523, stderr: 0.02278263530732116}
  zeta: {value: 0.30489400277932516, stderr: 0.00011543772557584658}
  M_R_kPa: {value: 120.90421831998627, stderr: 0.02733916236878539}
permanent:
  strain_rate: {value: 5.780066915333955e-08, stderr: 3.6898096682145816e-08}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 3.4143939476050775, stderr: 2.7991185016286275}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: shakedown
  note: strain rate 5.78007e-08 +- 3.68981e-08 per cycle over cycles 68-100 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.01704433791551853, stderr: 1.6445870899325728e-05}
  B_U: {value: 0.020802720336903172, stderr: 1.644324338128586e-05}
  M_R_fit: {value: 102.4301996609059, stderr: 0.010342040468393906}
  A_H_fit: 5.0462744336562274e-05
  A_H_paper_eq20: 6.307843042070283e-05
  A_H_loop: 5.0823610763994506e-05
  A_H_loop_stderr: 5.4152056465201684e-08
  n_points: 8787
  r2: 0.99991297893076
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 14, last_cycle: 100, cycles: 87}
  M_R_eq14: 100.79497628630529
  fixed_M_R:
    B_L: {value: 0.017037182815610126, stderr: 3.263878801045889e-05}
    B_U: {value: 0.020791616347382903, stderr: 3.263340481356724e-05}
    M_R: 100.79497628630529
    A_H_fit: 5.043839888399071e-05
    A_H_paper_eq20: 6.30479986049884e-05
    n_points: 8787
    r2: 0.9996572074839937
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00047634980879982176
  sigma1_error_max: 0.0022749130973340748
  sigma1_rms_error_max: 0.0005734989026795432
energy:
  A_H_loop: {value: 5.0872804931826295e-05, stderr: 5.389136473397711e-08}
  dissipated_energy_steady: 2.6628588805044926e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 2.59099e-05, wall stress errors 0.000350873, 0.000779336, unbalanced force 0.00199179"
  - "cyclic: cycles done"
warnings: []
