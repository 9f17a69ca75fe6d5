run:
  steps: 60149800
  cycles: 1000
  wall_time_s: 1294.760252878
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 0.001
  P0_2d: 1600
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8369656737803463
steady:
  first_cycle: 37
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 99.93003572426625, stderr: 0.0031603234248537564}
  zeta: {value: 0.18539753633658224, stderr: 2.01607762391065e-05}
  M_R_kPa: {value: 159.888057158826, stderr: 0.005056517479766011}
permanent:
  strain_rate: {value: 4.037354481341941e-08, stderr: 6.537008512479238e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.9042582417110225, stderr: 0.4872604457109958}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 4.03735e-08 +- 6.53701e-10 per cycle, but whether it is steady is not resolved (decay exponent 0.904258 +- 0.48726 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.018063767296663917, stderr: 7.8765382152601e-06}
  B_U: {value: 0.02220635970987743, stderr: 7.874218784454786e-06}
  M_R_fit: {value: 102.24042321586329, stderr: 0.004959958776463276}
  A_H_fit: 5.3693502675388465e-05
  A_H_paper_eq20: 6.711687834423559e-05
  A_H_loop: 5.407696522067029e-05
  A_H_loop_stderr: 6.199764737803587e-09
  n_points: 97364
  r2: 0.9997780391091791
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 37, last_cycle: 1000, cycles: 964}
  M_R_eq14: 99.89582107611548
  fixed_M_R:
    B_L: {value: 0.018057791237902014, stderr: 1.4532224604846617e-05}
    B_U: {value: 0.022197293599086045, stderr: 1.4527921976324291e-05}
    M_R: 99.89582107611548
    A_H_fit: 5.367344644931742e-05
    A_H_paper_eq20: 6.709180806164677e-05
    n_points: 97364
    r2: 0.9992444287540307
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0004949647076052863
  sigma1_error_max: 0.0031577527126447347
  sigma1_rms_error_max: 0.0009773528989079868
energy:
  A_H_loop: {value: 5.4103353621941686e-05, stderr: 6.111784405494282e-09}
  dissipated_energy_steady: 2.807992307853219e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 1.88479e-05, wall stress errors 0.000184936, 0.00041958, unbalanced force 0.00192895"
  - "cyclic: cycles done"
warnings: []
