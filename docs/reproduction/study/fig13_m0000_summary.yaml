run:
  steps: 6164200
  cycles: 100
  wall_time_s: 657.492169482
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.02
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8410329460230416
steady:
  first_cycle: 4
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 182.6093658924642, stderr: 0.05908068563029252}
  zeta: {value: 0.030199260261012488, stderr: 9.632834274122073e-05}
  M_R_kPa: {value: 219.13123907095704, stderr: 0.07089682275635102}
permanent:
  strain_rate: {value: -8.87130059561902e-10, stderr: 9.530446739656552e-10}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 5.99999999999995, stderr: 16.193122958704016}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: shakedown
  note: strain rate -8.8713e-10 +- 9.53045e-10 per cycle over cycles 68-100 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.0028647840122182694, stderr: 6.247972726783162e-05}
  B_U: {value: 0.004895595699285758, stderr: 6.248149871225549e-05}
  M_R_fit: {value: 183.44788239215177, stderr: 0.012660766378078593}
  A_H_fit: 1.0347172948672037e-08
  A_H_paper_eq20: 1.2933966185840045e-08
  A_H_loop: 1.0256531287029626e-08
  A_H_loop_stderr: 8.638392416777386e-11
  n_points: 9797
  r2: 0.9999533470226387
  residual_space: linear
  dsigma: 0.02
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 4, last_cycle: 100, cycles: 97}
  M_R_eq14: 182.58354702726206
  fixed_M_R:
    B_L: {value: 0.002863844941388777, stderr: 7.601585817654718e-05}
    B_U: {value: 0.00489412516647608, stderr: 7.601801075162472e-05}
    M_R: 182.58354702726206
    A_H_fit: 1.034396014381981e-08
    A_H_paper_eq20: 1.2929950179774765e-08
    n_points: 9797
    r2: 0.9999309356574071
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.009164993129005143
  sigma1_error_max: 0.0025647653886990973
  sigma1_rms_error_max: 0.0004116429948437394
energy:
  A_H_loop: {value: 1.0211130024257045e-08, stderr: 6.074888995662701e-11}
  dissipated_energy_steady: 9.928099294983335e-09
stages:
  - "compression: equilibrium: E_kin/E_el = 2.23699e-05, wall stress errors 0.000135627, 0.000143108, unbalanced force 0.00197335"
  - "cyclic: cycles done"
warnings: []
