run:
  steps: 18175800
  cycles: 300
  wall_time_s: 1182.239197731
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8825602973788883
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 92
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 33.45221397087899, stderr: 0.00030757011406791783}
  zeta: {value: 0.16201940729615583, stderr: 4.536297249320661e-06}
  M_R_kPa: {value: 321.14125412043825, stderr: 0.0029526730950520112}
permanent:
  strain_rate: {value: 1.7796557262559021e-07, stderr: 6.661094284928522e-10}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 0.3689926256396308, stderr: 0.11941407201254337}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: undetermined
  note: strain rate 1.77966e-07 +- 6.66109e-10 per cycle, but whether it is steady is not resolved (decay exponent 0.368993 +- 0.119414 over cycles 101-300 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.03600181398405571, stderr: 3.969201437307989e-05}
  B_U: {value: 0.0502611055546911, stderr: 3.9686494353768945e-05}
  M_R_fit: {value: 33.9194458640045, stderr: 0.002758681847652803}
  A_H_fit: 0.00011501722605166244
  A_H_paper_eq20: 0.00014377153256457803
  A_H_loop: 0.0001151979108645261
  A_H_loop_stderr: 1.0017152090213108e-08
  n_points: 21109
  r2: 0.9998626631349163
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 92, last_cycle: 300, cycles: 209}
  M_R_eq14: 33.45240220248051
  fixed_M_R:
    B_L: {value: 0.03599706032971214, stderr: 6.144047735638696e-05}
    B_U: {value: 0.050252503218950986, stderr: 6.143189872800524e-05}
    M_R: 33.45240220248051
    A_H_fit: 0.00011499941806488417
    A_H_paper_eq20: 0.0001437492725811052
    n_points: 21109
    r2: 0.9996709129443128
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0006905225531362416
  sigma1_error_max: 0.0047081574594043385
  sigma1_rms_error_max: 0.001068148896197108
energy:
  A_H_loop: {value: 0.00011527451604807157, stderr: 9.915347523813757e-09}
  dissipated_energy_steady: 6.209104558216914e-05
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 8.64826e-05, wall stress errors 0.000872785, 0.000675124, unbalanced force 0.00193672), then at friction 0.1: equilibrium: E_kin/E_el = 2.28074e-05, wall stress errors 0.000193037, 0.000425156, unbalanced force 0.00175828"
  - "cyclic: cycles done"
warnings: []
