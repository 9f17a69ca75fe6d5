run:
  steps: 18175800
  cycles: 300
  wall_time_s: 611.436094595
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.3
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
  first_cycle: 25
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 28.396127489018816, stderr: 0.00950959461661553}
  zeta: {value: 0.27224170899263134, stderr: 0.00016635517919915102}
  M_R_kPa: {value: 272.60282389458064, stderr: 0.09129210831950908}
permanent:
  strain_rate: {value: 8.362125535084793e-07, stderr: 1.213503532703606e-08}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 0.9621914140040781, stderr: 4.633824158242607}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: undetermined
  note: strain rate 8.36213e-07 +- 1.2135e-08 per cycle, but whether it is steady is not resolved (decay exponent 0.962191 +- 4.63382 over cycles 101-300 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.04789194685256495, stderr: 5.990017095635057e-05}
  B_U: {value: 0.06788872163248952, stderr: 5.987163639935376e-05}
  M_R_fit: {value: 29.14347382212866, stderr: 0.0046089699470816155}
  A_H_fit: 0.000521013008182745
  A_H_paper_eq20: 0.0006512662602284313
  A_H_loop: 0.0005220244454216017
  A_H_loop_stderr: 5.837428047757332e-07
  n_points: 27876
  r2: 0.9993358932080987
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 25, last_cycle: 300, cycles: 276}
  M_R_eq14: 28.395903592544535
  fixed_M_R:
    B_L: {value: 0.04787802958088073, stderr: 8.458759977574633e-05}
    B_U: {value: 0.06786639858262782, stderr: 8.454717519056175e-05}
    M_R: 28.395903592544535
    A_H_fit: 0.0005208499267357884
    A_H_paper_eq20: 0.0006510624084197354
    n_points: 27876
    r2: 0.9986756230042424
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00040358642333637447
  sigma1_error_max: 0.014523504663642273
  sigma1_rms_error_max: 0.0034483828694246493
energy:
  A_H_loop: {value: 0.0005223851202955737, stderr: 5.834619922093212e-07}
  dissipated_energy_steady: 0.0002621201840317795
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 8.64826e-05, wall stress errors 0.000872785, 0.000675124, unbalanced force 0.00193672), then at friction 0.1: equilibrium: E_kin/E_el = 2.28074e-05, wall stress errors 0.000193037, 0.000425156, unbalanced force 0.00175828"
  - "cyclic: cycles done"
warnings: []
