run:
  steps: 60193200
  cycles: 1000
  wall_time_s: 785.319620827
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 0.4799999999999999
  stress_unit: kPa
  P0_over_kn: 3e-04
  P0_2d: 479.99999999999994
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8294786662090566
steady:
  first_cycle: 53
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 199.4231742980798, stderr: 0.007750262711224757}
  zeta: {value: 0.22443786479068092, stderr: 2.6508736450436086e-05}
  M_R_kPa: {value: 95.72312366307828, stderr: 0.0037201261013878827}
permanent:
  strain_rate: {value: 1.238988071416e-08, stderr: 4.023524952183422e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 1.6614383575119969, stderr: 1.432190987292116}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.23899e-08 +- 4.02352e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.011281333926193878, stderr: 4.472443574267482e-06}
  B_U: {value: 0.013150439636568367, stderr: 4.469655553632646e-06}
  M_R_fit: {value: 204.2887052681555, stderr: 0.011192937595728964}
  A_H_fit: 3.2575698083683e-05
  A_H_paper_eq20: 4.0719622604603745e-05
  A_H_loop: 3.257664886659539e-05
  A_H_loop_stderr: 3.4505025562967495e-09
  n_points: 95748
  r2: 0.9997259383149475
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 53, last_cycle: 1000, cycles: 948}
  M_R_eq14: 199.40451490477795
  fixed_M_R:
    B_L: {value: 0.011271578961435859, stderr: 7.858358533563151e-06}
    B_U: {value: 0.013138317796068487, stderr: 7.853408767272785e-06}
    M_R: 199.40451490477795
    A_H_fit: 3.2546529010005794e-05
    A_H_paper_eq20: 4.068316126250725e-05
    n_points: 95748
    r2: 0.9991538699168444
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0003972140455298651
  sigma1_error_max: 0.0025459297462757657
  sigma1_rms_error_max: 0.0008005494131907339
energy:
  A_H_loop: {value: 3.261089837254395e-05, stderr: 3.3989402351134496e-09}
  dissipated_energy_steady: 1.694760803855847e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 2.76883e-05, wall stress errors 0.000113053, 0.000355704, unbalanced force 0.00197258"
  - "cyclic: cycles done"
warnings: []
