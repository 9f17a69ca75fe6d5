run:
  steps: 60123000
  cycles: 1000
  wall_time_s: 3812.031284356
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
  solid_fraction_start: 0.8801546965752027
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 58
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 34.47685668945276, stderr: 0.000307232037259442}
  zeta: {value: 0.15081111622352242, stderr: 7.016151540674841e-06}
  M_R_kPa: {value: 330.9778242187465, stderr: 0.0029494275576906434}
permanent:
  strain_rate: {value: 7.615535387148081e-08, stderr: 3.5137206431369217e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.22410115393607527, stderr: 0.2519666560619513}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 7.61554e-08 +- 3.51372e-10 per cycle, but whether it is steady is not resolved (decay exponent -0.224101 +- 0.251967 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.02917468528175195, stderr: 2.0512678364985237e-05}
  B_U: {value: 0.04059221410760987, stderr: 2.051163158617088e-05}
  M_R_fit: {value: 34.87611388214643, stderr: 0.0011304390644926378}
  A_H_fit: 3.9243880906516016e-05
  A_H_paper_eq20: 4.905485113314502e-05
  A_H_loop: 3.948011690851929e-05
  A_H_loop_stderr: 2.36228732803289e-09
  n_points: 95243
  r2: 0.9999005798795348
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 58, last_cycle: 1000, cycles: 943}
  M_R_eq14: 34.481857912038805
  fixed_M_R:
    B_L: {value: 0.0291730124755341, stderr: 3.1152948646288466e-05}
    B_U: {value: 0.04058781193911377, stderr: 3.115135395261644e-05}
    M_R: 34.481857912038805
    A_H_fit: 3.924046373323942e-05
    A_H_paper_eq20: 4.905057966654928e-05
    n_points: 95243
    r2: 0.9997706850095412
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0011337901261146994
  sigma1_error_max: 0.01242386246776428
  sigma1_rms_error_max: 0.004673066325618679
energy:
  A_H_loop: {value: 3.95042527408896e-05, stderr: 2.3623453175210465e-09}
  dissipated_energy_steady: 2.0723488468654107e-05
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 8.26396e-05, wall stress errors 0.00139473, 0.00167766, unbalanced force 0.00197905), then at friction 0.1: equilibrium: E_kin/E_el = 6.17048e-05, wall stress errors 0.00136783, 0.00125157, unbalanced force 0.0019182"
  - "cyclic: cycles done"
warnings: []
