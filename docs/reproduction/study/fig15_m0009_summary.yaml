run:
  steps: 6134800
  cycles: 100
  wall_time_s: 343.60611571699997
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
  solid_fraction_start: 0.8544297810922282
preparation:
  friction: 0.01
  trials: 0
steady:
  first_cycle: 7
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 103.44930501518992, stderr: 0.009842293746153506}
  zeta: {value: 0.18575260222195925, stderr: 4.966742938811413e-05}
  M_R_kPa: {value: 165.5188880243039, stderr: 0.01574766999384561}
permanent:
  strain_rate: {value: 1.6272168629417456e-07, stderr: 1.62717381992114e-08}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -1.3300780905874836, stderr: 2.889591997779852}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 1.62722e-07 +- 1.62717e-08 per cycle, but whether it is steady is not resolved (decay exponent -1.33008 +- 2.88959 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.015837187488121948, stderr: 1.2786711177195866e-05}
  B_U: {value: 0.020509137425578625, stderr: 1.2782584747023128e-05}
  M_R_fit: {value: 104.55947578966438, stderr: 0.008414103800725341}
  A_H_fit: 4.8461766551600775e-05
  A_H_paper_eq20: 6.0577208189500964e-05
  A_H_loop: 4.840650254361313e-05
  A_H_loop_stderr: 1.278755840774807e-08
  n_points: 9494
  r2: 0.9999401995687891
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 7, last_cycle: 100, cycles: 94}
  M_R_eq14: 103.40581119366982
  fixed_M_R:
    B_L: {value: 0.015833868356470496, stderr: 2.2238853780760232e-05}
    B_U: {value: 0.020504155513672125, stderr: 2.223162814970616e-05}
    M_R: 103.40581119366982
    A_H_fit: 4.8450698493523504e-05
    A_H_paper_eq20: 6.056337311690437e-05
    n_points: 9494
    r2: 0.9998190916211734
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0005238276578855266
  sigma1_error_max: 0.00654875677971023
  sigma1_rms_error_max: 0.0018362439991633805
energy:
  A_H_loop: {value: 4.8420368445694406e-05, stderr: 1.2763007166887388e-08}
  dissipated_energy_steady: 2.5684820199035863e-05
stages:
  - "compression: prepared at friction 0.01 (equilibrium: E_kin/E_el = 7.72944e-05, wall stress errors 0.000891476, 0.00119225, unbalanced force 0.00190872), then at friction 0.1: equilibrium: E_kin/E_el = 3.395e-05, wall stress errors 0.000301257, 2.0223e-05, unbalanced force 0.00194836"
  - "cyclic: cycles done"
warnings: []
