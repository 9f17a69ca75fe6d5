run:
  steps: 18175800
  cycles: 300
  wall_time_s: 838.129429302
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.1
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
  first_cycle: 38
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 36.761495098658195, stderr: 0.00017634762665740333}
  zeta: {value: 0.10439854028292814, stderr: 3.593405029112042e-06}
  M_R_kPa: {value: 352.91035294711867, stderr: 0.001692937215911072}
permanent:
  strain_rate: {value: 1.2676156360804635e-08, stderr: 3.0054377449520124e-10}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 0.07580992614685889, stderr: 0.4963610033512286}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: shakedown
  note: strain rate 1.26762e-08 +- 3.00544e-10 per cycle over cycles 201-300 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.02287101427906419, stderr: 1.5702056613394883e-05}
  B_U: {value: 0.03275463145523785, stderr: 1.570139968096063e-05}
  M_R_fit: {value: 36.94732123484345, stderr: 0.0006474564040816202}
  A_H_fit: 9.270940955717008e-06
  A_H_paper_eq20: 1.1588676194646261e-05
  A_H_loop: 9.29333007807263e-06
  A_H_loop_stderr: 4.02314157318823e-10
  n_points: 26563
  r2: 0.9999918601329887
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 38, last_cycle: 300, cycles: 263}
  M_R_eq14: 36.76112270922533
  fixed_M_R:
    B_L: {value: 0.02286971904823716, stderr: 3.196962755799524e-05}
    B_U: {value: 0.03275212853080727, stderr: 3.1968286473622984e-05}
    M_R: 36.76112270922533
    A_H_fit: 9.27030792984074e-06
    A_H_paper_eq20: 1.1587884912300928e-05
    n_points: 26563
    r2: 0.99996625606142
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0020628757373633813
  sigma1_error_max: 0.005312014001199072
  sigma1_rms_error_max: 0.0010663952783335098
energy:
  A_H_loop: {value: 9.29873914475524e-06, stderr: 3.9232917718995656e-10}
  dissipated_energy_steady: 4.946244917540912e-06
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 8.64826e-05, wall stress errors 0.000872785, 0.000675124, unbalanced force 0.00193672), then at friction 0.1: equilibrium: E_kin/E_el = 2.28074e-05, wall stress errors 0.000193037, 0.000425156, unbalanced force 0.00175828"
  - "cyclic: cycles done"
warnings: []
