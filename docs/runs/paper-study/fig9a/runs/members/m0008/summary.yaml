run:
  steps: 60141600
  cycles: 1000
  wall_time_s: 1604.515217157
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 16
  stress_unit: kPa
  P0_over_kn: 0.01
  P0_2d: 16000
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.9081925660141474
steady:
  first_cycle: 7
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 27.143828080322926, stderr: 0.0004430301946664623}
  zeta: {value: 0.14484835389064862, stderr: 1.1170212277087863e-05}
  M_R_kPa: {value: 434.3012492851668, stderr: 0.007088483114663396}
permanent:
  strain_rate: {value: 2.8742552001621144e-07, stderr: 1.2491450079683713e-09}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.006280139354901968, stderr: 0.20337696174062966}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 2.87426e-07 +- 1.24915e-09 per cycle, but whether it is steady is not resolved (decay exponent -0.00628014 +- 0.203377 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.0218474012528833, stderr: 1.1367063725236376e-05}
  B_U: {value: 0.03468565031298307, stderr: 1.136584599863e-05}
  M_R_fit: {value: 27.377870993437757, stderr: 0.0005151661931868155}
  A_H_fit: 7.537740208782183e-05
  A_H_paper_eq20: 9.422175260977729e-05
  A_H_loop: 7.581052251473217e-05
  A_H_loop_stderr: 5.018232199485235e-09
  n_points: 100394
  r2: 0.9999646211269698
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 7, last_cycle: 1000, cycles: 994}
  M_R_eq14: 27.143447284716526
  fixed_M_R:
    B_L: {value: 0.02184618190255073, stderr: 2.0008431513306477e-05}
    B_U: {value: 0.034682634465785414, stderr: 2.000628526056291e-05}
    M_R: 27.143447284716526
    A_H_fit: 7.537175515778156e-05
    A_H_paper_eq20: 9.421469394722694e-05
    n_points: 100394
    r2: 0.9998903830169209
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.001394299027477689
  sigma1_error_max: 0.00473480615170363
  sigma1_rms_error_max: 0.0018015630261605368
energy:
  A_H_loop: {value: 7.586467135522614e-05, stderr: 4.680289463953698e-09}
  dissipated_energy_steady: 3.841984431903375e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 1.69893e-05, wall stress errors 0.000736378, 0.000453424, unbalanced force 0.00190871"
  - "cyclic: cycles done"
warnings: []
