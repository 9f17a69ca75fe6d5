run:
  steps: 60123000
  cycles: 1000
  wall_time_s: 4453.175971952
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
  solid_fraction_start: 0.8801546965752027
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 31
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 30.44725550495538, stderr: 0.0018883598743274217}
  zeta: {value: 0.26130465230239475, stderr: 2.221548805222622e-05}
  M_R_kPa: {value: 292.29365284757165, stderr: 0.01812825479354325}
permanent:
  strain_rate: {value: 1.0566711778734217e-07, stderr: 1.0794112568848226e-09}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.33509506695109015, stderr: 0.4170555355251384}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 1.05667e-07 +- 1.07941e-09 per cycle, but whether it is steady is not resolved (decay exponent 0.335095 +- 0.417056 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.030618694862939146, stderr: 1.1308116216280319e-05}
  B_U: {value: 0.046787159390158956, stderr: 1.130579764355527e-05}
  M_R_fit: {value: 30.790216073011482, stderr: 0.0009710448398363416}
  A_H_fit: 0.0003483263441389414
  A_H_paper_eq20: 0.0004354079301736768
  A_H_loop: 0.0003503246833143785
  A_H_loop_stderr: 6.270117307777313e-08
  n_points: 97970
  r2: 0.9999049233398415
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 31, last_cycle: 1000, cycles: 970}
  M_R_eq14: 30.446490680530815
  fixed_M_R:
    B_L: {value: 0.030614897975551194, stderr: 1.717940241742248e-05}
    B_U: {value: 0.04678073749762513, stderr: 1.7175865951238142e-05}
    M_R: 30.446490680530815
    A_H_fit: 0.00034828035962929343
    A_H_paper_eq20: 0.0004353504495366168
    n_points: 97970
    r2: 0.9997805607491091
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0005753212059698767
  sigma1_error_max: 0.017828064018979628
  sigma1_rms_error_max: 0.005675687915499647
energy:
  A_H_loop: {value: 0.00035054204014599077, stderr: 6.239957448324762e-08}
  dissipated_energy_steady: 0.00017372058930215567
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 8.26396e-05, wall stress errors 0.00139473, 0.00167766, unbalanced force 0.00197905), then at friction 0.1: equilibrium: E_kin/E_el = 6.17048e-05, wall stress errors 0.00136783, 0.00125157, unbalanced force 0.0019182"
  - "cyclic: cycles done"
warnings: []
