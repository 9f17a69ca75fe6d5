run:
  steps: 18175800
  cycles: 300
  wall_time_s: 1640.18328357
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
  solid_fraction_start: 0.8825602973788883
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 106
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 34.83681659634938, stderr: 0.00018295755327653792}
  zeta: {value: 0.13440305657340387, stderr: 1.8680636671377004e-06}
  M_R_kPa: {value: 334.433439324954, stderr: 0.001756392511454764}
permanent:
  strain_rate: {value: 6.047611228537571e-08, stderr: 3.604272399681743e-10}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 1.6011185240615506, stderr: 0.21243929115448734}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: decaying
  note: "the strain rate is still falling (rate ~ N^-alpha, decay exponent 1.60112 +- 0.212439 over cycles 101-300 (tolerance 0.2)): post-compaction is not over, the rate 6.04761e-08 per cycle over cycles 201-300 is not a steady rate; run more cycles"
hysteresis:
  B_L: {value: 0.03165139456066717, stderr: 3.387442506943111e-05}
  B_U: {value: 0.042965329632410856, stderr: 3.3870863889689886e-05}
  M_R_fit: {value: 35.1624197620374, stderr: 0.0018974990295274707}
  A_H_fit: 4.197190735860638e-05
  A_H_paper_eq20: 5.2464884198257984e-05
  A_H_loop: 4.195867342502341e-05
  A_H_loop_stderr: 1.7239879344186978e-09
  n_points: 19695
  r2: 0.9999430788170787
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 106, last_cycle: 300, cycles: 195}
  M_R_eq14: 34.837527310923385
  fixed_M_R:
    B_L: {value: 0.03164850799419952, stderr: 5.373699833234158e-05}
    B_U: {value: 0.042960235687143564, stderr: 5.373133520895935e-05}
    M_R: 34.837527310923385
    A_H_fit: 4.196741832075548e-05
    A_H_paper_eq20: 5.245927290094434e-05
    n_points: 19695
    r2: 0.9998567485528652
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.001065323827314962
  sigma1_error_max: 0.004009067681391754
  sigma1_rms_error_max: 0.0006876519284061043
energy:
  A_H_loop: {value: 4.198866805511678e-05, stderr: 1.7011002935496325e-09}
  dissipated_energy_steady: 2.2146950979190717e-05
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 8.64826e-05, wall stress errors 0.000872785, 0.000675124, unbalanced force 0.00193672), then at friction 0.1: equilibrium: E_kin/E_el = 2.28074e-05, wall stress errors 0.000193037, 0.000425156, unbalanced force 0.00175828"
  - "cyclic: cycles done"
warnings: []
