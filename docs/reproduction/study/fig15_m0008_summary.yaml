run:
  steps: 6102800
  cycles: 100
  wall_time_s: 265.81198119
  particles: 400
  scene: fig11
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
  solid_fraction_start: 0.8477164744312379
preparation:
  friction: 0.01
  trials: 0
steady:
  first_cycle: 7
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 111.69585343240588, stderr: 0.004893625681288105}
  zeta: {value: 0.15451568400652857, stderr: 2.942275901897485e-05}
  M_R_kPa: {value: 178.71336549184943, stderr: 0.007829801090060968}
permanent:
  strain_rate: {value: 1.2244785299170441e-08, stderr: 8.036095052048617e-09}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 5.99999999999995, stderr: 4.327614656167141}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: shakedown
  note: strain rate 1.22448e-08 +- 8.0361e-09 per cycle over cycles 68-100 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.01282821957968831, stderr: 8.527631247476504e-06}
  B_U: {value: 0.01663824279641399, stderr: 8.526206881703093e-06}
  M_R_fit: {value: 112.61291724262622, stderr: 0.006513539251436931}
  A_H_fit: 3.928861650146975e-05
  A_H_paper_eq20: 4.911077062683718e-05
  A_H_loop: 3.93314093048789e-05
  A_H_loop_stderr: 7.150159274188565e-09
  n_points: 9494
  r2: 0.9999689035119675
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 7, last_cycle: 100, cycles: 94}
  M_R_eq14: 111.70400136144416
  fixed_M_R:
    B_L: {value: 0.012826524261628156, stderr: 1.497766991494788e-05}
    B_U: {value: 0.016635676389889723, stderr: 1.4975148876741184e-05}
    M_R: 111.70400136144416
    A_H_fit: 3.9282934202023845e-05
    A_H_paper_eq20: 4.9103667752529805e-05
    n_points: 9494
    r2: 0.9999040622226298
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.000632993876453122
  sigma1_error_max: 0.011991181219569547
  sigma1_rms_error_max: 0.004817517806245868
energy:
  A_H_loop: {value: 3.937448596077785e-05, stderr: 7.186403117428939e-09}
  dissipated_energy_steady: 2.0221885609242507e-05
stages:
  - "compression: prepared at friction 0.01 (equilibrium: E_kin/E_el = 8.44691e-05, wall stress errors 0.0011276, 0.00103132, unbalanced force 0.00184992), then at friction 0.1: equilibrium: E_kin/E_el = 9.71637e-05, wall stress errors 0.000880192, 0.000267527, unbalanced force 0.00187605"
  - "cyclic: cycles done"
warnings: []
