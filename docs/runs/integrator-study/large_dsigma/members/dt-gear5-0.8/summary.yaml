run:
  steps: 3597100
  cycles: 100
  wall_time_s: 50.481733999
  particles: 400
  scene: integrator-large-dsigma/dt-gear5-0.8
  program: ratchet 0.1.0
loading:
  P0: 0.2
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 200
  dsigma: 0.3
  period_ts: 2000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.819523832010979
steady:
  first_cycle: 18
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 201.4753012156359, stderr: 1.715706824809374}
  zeta: {value: 0.5977844411857179, stderr: 0.004132837745680646}
  M_R_kPa: {value: 40.29506024312718, stderr: 0.34314136496187486}
permanent:
  strain_rate: {value: 0.00013713501221618906, stderr: 8.218249907624083e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 0.2671704549399121, stderr: 0.5075659222617462}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000137135 +- 8.21825e-06 per cycle, but whether it is steady is not resolved (decay exponent 0.26717 +- 0.507566 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.016481364391952615, stderr: 0.00013776287479585578}
  B_U: {value: 0.026990391249712004, stderr: 0.0001384739915156251}
  M_R_fit: {value: 214.03856033100132, stderr: 0.5648168364594661}
  A_H_fit: 0.00019562290038749078
  A_H_paper_eq20: 0.0002445286254843634
  A_H_loop: 0.00022268766709070858
  A_H_loop_stderr: 6.574645747987121e-06
  n_points: 16765
  r2: 0.9189762729776116
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.72826121864264
  fixed_M_R:
    B_L: {value: 0.016545021994280287, stderr: 0.00014408915202549367}
    B_U: {value: 0.02700676733609478, stderr: 0.00014484207979359698}
    M_R: 193.72826121864264
    A_H_fit: 0.0001959830519866878
    A_H_paper_eq20: 0.00024497881498335974
    n_points: 16765
    r2: 0.9113466694317419
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -0.000112087)"]
checks:
  energy_balance_error_max: 0.0002325505256977164
  sigma1_error_max: 0.20767930443875504
  sigma1_rms_error_max: 0.024690527670662685
energy:
  A_H_loop: {value: 0.0002226433407132101, stderr: 6.536858502628126e-06}
  dissipated_energy_steady: 0.00014041461990202593
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
