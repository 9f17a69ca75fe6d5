run:
  steps: 60088800
  cycles: 1000
  wall_time_s: 1270.741508509
  particles: 400
  scene: fig10
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 0.001
  P0_2d: 1600
  dsigma: 0.1
  period_ts: 3000
  mu: 0.05
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.842796330865432
preparation:
  friction: 0.01
  trials: 0
steady:
  first_cycle: 14
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 92.70592425676234, stderr: 0.001854645696658117}
  zeta: {value: 0.22446331741792833, stderr: 1.3383436084185947e-05}
  M_R_kPa: {value: 148.32947881081975, stderr: 0.0029674331146529874}
permanent:
  strain_rate: {value: 7.403976271940562e-09, stderr: 2.6489638006045557e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.5844407478356527, stderr: 1.770452288364423}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 7.40398e-09 +- 2.64896e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.04241812430754964, stderr: 1.5122433054625417e-05}
  B_U: {value: 0.048560776958543606, stderr: 1.5119948287275668e-05}
  M_R_fit: {value: 94.90247789747237, stderr: 0.004099205077262859}
  A_H_fit: 1.516315021101554e-05
  A_H_paper_eq20: 1.8953937763769432e-05
  A_H_loop: 1.5238695106546399e-05
  A_H_loop_stderr: 9.98915617520785e-10
  n_points: 99687
  r2: 0.9998204105295388
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 14, last_cycle: 1000, cycles: 987}
  M_R_eq14: 92.73428750523902
  fixed_M_R:
    B_L: {value: 0.0423987936321673, stderr: 3.0014286971516243e-05}
    B_U: {value: 0.048533985954148956, stderr: 3.000927821924257e-05}
    M_R: 92.73428750523902
    A_H_fit: 1.5155463264386049e-05
    A_H_paper_eq20: 1.894432908048256e-05
    n_points: 99687
    r2: 0.9992925424781194
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0004566067082770881
  sigma1_error_max: 0.008396661268869288
  sigma1_rms_error_max: 0.0023386773937919838
energy:
  A_H_loop: {value: 1.5248279292462621e-05, stderr: 9.831134003294017e-10}
  dissipated_energy_steady: 7.912788985379791e-06
stages:
  - "compression: prepared at friction 0.01 (equilibrium: E_kin/E_el = 9.83437e-05, wall stress errors 0.00152449, 0.00103698, unbalanced force 0.00180295), then at friction 0.05: equilibrium: E_kin/E_el = 4.70156e-05, wall stress errors 0.000331946, 0.000693878, unbalanced force 0.0019718"
  - "cyclic: cycles done"
warnings: []
