run:
  steps: 18175800
  cycles: 300
  wall_time_s: 666.583320221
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
  solid_fraction_start: 0.8825602973788883
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 32
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 37.79632941141226, stderr: 8.530257786896591e-05}
  zeta: {value: 0.0818903577246531, stderr: 2.0036846565818216e-06}
  M_R_kPa: {value: 362.8447623495577, stderr: 0.0008189047475420727}
permanent:
  strain_rate: {value: 1.2932480933224359e-09, stderr: 1.0399191665697556e-10}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 0.30573249143801673, stderr: 0.9761363424222778}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: shakedown
  note: strain rate 1.29325e-09 +- 1.03992e-10 per cycle over cycles 201-300 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.012503489276762817, stderr: 1.603262995627432e-05}
  B_U: {value: 0.024776732634139497, stderr: 1.603275391109602e-05}
  M_R_fit: {value: 37.89375344976799, stderr: 0.0003476914589408999}
  A_H_fit: 7.76671289810465e-07
  A_H_paper_eq20: 9.708391122630811e-07
  A_H_loop: 7.878299499064794e-07
  A_H_loop_stderr: 3.778617722980751e-11
  n_points: 27169
  r2: 0.9999977133172455
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 32, last_cycle: 300, cycles: 269}
  M_R_eq14: 37.79666811317453
  fixed_M_R:
    B_L: {value: 0.01250308916027509, stderr: 3.15997285251783e-05}
    B_U: {value: 0.02477520711662711, stderr: 3.15999711360744e-05}
    M_R: 37.79666811317453
    A_H_fit: 7.766311724354625e-07
    A_H_paper_eq20: 9.707889655443283e-07
    n_points: 27169
    r2: 0.9999911166029896
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.005349113901814879
  sigma1_error_max: 0.003712539192541442
  sigma1_rms_error_max: 0.0007486137507439855
energy:
  A_H_loop: {value: 7.883640871623302e-07, stderr: 3.84749776034002e-11}
  dissipated_energy_steady: 4.734932379534437e-07
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 8.64826e-05, wall stress errors 0.000872785, 0.000675124, unbalanced force 0.00193672), then at friction 0.1: equilibrium: E_kin/E_el = 2.28074e-05, wall stress errors 0.000193037, 0.000425156, unbalanced force 0.00175828"
  - "cyclic: cycles done"
warnings: []
