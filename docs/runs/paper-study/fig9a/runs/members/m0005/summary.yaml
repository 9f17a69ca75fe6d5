run:
  steps: 60166200
  cycles: 1000
  wall_time_s: 998.649736008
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
  solid_fraction_start: 0.8435481718665965
steady:
  first_cycle: 23
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 87.73860269902073, stderr: 0.0023846850672060516}
  zeta: {value: 0.24954759416754063, stderr: 2.0402017204307046e-05}
  M_R_kPa: {value: 140.38176431843317, stderr: 0.003815496107529683}
permanent:
  strain_rate: {value: 3.878997432770282e-08, stderr: 6.808875882252262e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.36839326249378523, stderr: 0.543548731162597}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 3.879e-08 +- 6.80888e-10 per cycle, but whether it is steady is not resolved (decay exponent 0.368393 +- 0.543549 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.019085023991886697, stderr: 7.054631163532939e-06}
  B_U: {value: 0.023979875869622014, stderr: 7.052827069691626e-06}
  M_R_fit: {value: 89.73979643682895, stderr: 0.0034162380025443612}
  A_H_fit: 5.7419866482011636e-05
  A_H_paper_eq20: 7.177483310251454e-05
  A_H_loop: 5.748657639655324e-05
  A_H_loop_stderr: 4.714510246947806e-09
  n_points: 98778
  r2: 0.9998608758311864
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 23, last_cycle: 1000, cycles: 978}
  M_R_eq14: 87.76684193007186
  fixed_M_R:
    B_L: {value: 0.019075467037377856, stderr: 1.5015159836917137e-05}
    B_U: {value: 0.02396530045752755, stderr: 1.5011267555275862e-05}
    M_R: 87.76684193007186
    A_H_fit: 5.738768999320721e-05
    A_H_paper_eq20: 7.173461249150901e-05
    n_points: 98778
    r2: 0.9993697388181895
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0005118570898651806
  sigma1_error_max: 0.005693710258760198
  sigma1_rms_error_max: 0.001203932431000049
energy:
  A_H_loop: {value: 5.7513713898799454e-05, stderr: 4.617049871164124e-09}
  dissipated_energy_steady: 2.9362260031254542e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 2.30744e-05, wall stress errors 0.000650562, 5.65994e-05, unbalanced force 0.00193821"
  - "cyclic: cycles done"
warnings: []
