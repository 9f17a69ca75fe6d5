run:
  steps: 6164200
  cycles: 100
  wall_time_s: 586.928536707
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.1
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8410329460230416
steady:
  first_cycle: 15
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 172.52360152281835, stderr: 0.028512832457374397}
  zeta: {value: 0.06761673130410664, stderr: 0.00012221085538611725}
  M_R_kPa: {value: 207.02832182738203, stderr: 0.03421539894884928}
permanent:
  strain_rate: {value: 1.6068282541652277e-08, stderr: 1.4743879006390034e-08}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -3.999999999999889, stderr: 8.036474659958493}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: shakedown
  note: strain rate 1.60683e-08 +- 1.47439e-08 per cycle over cycles 68-100 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.00564429730494564, stderr: 1.777919620870723e-05}
  B_U: {value: 0.008020277602000019, stderr: 1.7778181060631652e-05}
  M_R_fit: {value: 174.8162324424506, stderr: 0.01635674955138334}
  A_H_fit: 2.2774291511576104e-06
  A_H_paper_eq20: 2.846786438947013e-06
  A_H_loop: 2.3094763241302836e-06
  A_H_loop_stderr: 4.328907183069584e-09
  n_points: 8686
  r2: 0.9999241977445542
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 15, last_cycle: 100, cycles: 86}
  M_R_eq14: 172.5778892109273
  fixed_M_R:
    B_L: {value: 0.005643208279448241, stderr: 3.186712754546648e-05}
    B_U: {value: 0.0080177864220192, stderr: 3.186529484191801e-05}
    M_R: 172.5778892109273
    A_H_fit: 2.276832450244574e-06
    A_H_paper_eq20: 2.8460405628057176e-06
    n_points: 8686
    r2: 0.999756446812283
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.001773225515381675
  sigma1_error_max: 0.0029566131456519873
  sigma1_rms_error_max: 0.0003967700280051571
energy:
  A_H_loop: {value: 2.3111087258345036e-06, stderr: 4.424343084897592e-09}
  dissipated_energy_steady: 1.2857430674775941e-06
stages:
  - "compression: equilibrium: E_kin/E_el = 2.23699e-05, wall stress errors 0.000135627, 0.000143108, unbalanced force 0.00197335"
  - "cyclic: cycles done"
warnings: []
