run:
  steps: 6172600
  cycles: 100
  wall_time_s: 210.755524221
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
  kt_over_kn: 0.1
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8506136468000458
preparation:
  friction: 0.01
  trials: 0
steady:
  first_cycle: 4
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 90.53081197419019, stderr: 0.004049294924634986}
  zeta: {value: 0.24566571209568505, stderr: 3.422467428847885e-05}
  M_R_kPa: {value: 144.8492991587043, stderr: 0.006478871879415978}
permanent:
  strain_rate: {value: 2.5061255475141243e-08, stderr: 9.56934867393588e-09}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 1.1500954626052766, stderr: 1.9441511453795006}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 2.50613e-08 +- 9.56935e-09 per cycle, but whether it is steady is not resolved (decay exponent 1.1501 +- 1.94415 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.00865973623476043, stderr: 1.1861949800002135e-05}
  B_U: {value: 0.012885420863452094, stderr: 1.1859165329975553e-05}
  M_R_fit: {value: 91.14821247436943, stderr: 0.005924899474481202}
  A_H_fit: 2.872687613095004e-05
  A_H_paper_eq20: 3.590859516368754e-05
  A_H_loop: 2.8678450312061066e-05
  A_H_loop_stderr: 6.250819156073638e-09
  n_points: 9797
  r2: 0.9999589290316967
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 4, last_cycle: 100, cycles: 97}
  M_R_eq14: 90.53594534063285
  fixed_M_R:
    B_L: {value: 0.008658580781302912, stderr: 1.7209702426223416e-05}
    B_U: {value: 0.012883390434267512, stderr: 1.720564686923682e-05}
    M_R: 90.53594534063285
    A_H_fit: 2.8722628287427236e-05
    A_H_paper_eq20: 3.590328535928404e-05
    n_points: 9797
    r2: 0.9999135402009378
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0009649742965463229
  sigma1_error_max: 0.010462085108027486
  sigma1_rms_error_max: 0.004109034310858901
energy:
  A_H_loop: {value: 2.870275725644352e-05, stderr: 5.612480973027273e-09}
  dissipated_energy_steady: 1.5210533036237961e-05
stages:
  - "compression: prepared at friction 0.01 (equilibrium: E_kin/E_el = 9.89031e-05, wall stress errors 0.000148035, 0.000168434, unbalanced force 0.00178104), then at friction 0.1: equilibrium: E_kin/E_el = 9.68041e-05, wall stress errors 0.000271386, 0.000254235, unbalanced force 0.00196908"
  - "cyclic: cycles done"
warnings: []
