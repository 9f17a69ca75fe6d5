run:
  steps: 8263800
  cycles: 100
  wall_time_s: 105.583307754
  particles: 400
  scene: integrator-large-dsigma/t0-x2
  program: ratchet 0.1.0
loading:
  P0: 0.2
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 200
  dsigma: 0.3
  period_ts: 4000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.819523832010979
steady:
  first_cycle: 24
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 231.70758604890418, stderr: 1.3323319645354847}
  zeta: {value: 0.5364374402766967, stderr: 0.002289917405539317}
  M_R_kPa: {value: 46.34151720978084, stderr: 0.26646639290709695}
permanent:
  strain_rate: {value: 0.00010937613173791274, stderr: 2.9304894160197307e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -0.7434866508547477, stderr: 0.49363559082411623}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000109376 +- 2.93049e-06 per cycle, but whether it is steady is not resolved (decay exponent -0.743487 +- 0.493636 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.01122103593244732, stderr: 5.625582669678809e-05}
  B_U: {value: 0.018881630556909147, stderr: 5.6180119252491895e-05}
  M_R_fit: {value: 245.73008033522746, stderr: 0.3078540858959551}
  A_H_fit: 0.00013546199920210408
  A_H_paper_eq20: 0.00016932749900263014
  A_H_loop: 0.000140231595284635
  A_H_loop_stderr: 2.0663935446950097e-06
  n_points: 15477
  r2: 0.9806351481006698
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 24, last_cycle: 100, cycles: 77}
  M_R_eq14: 229.62346245442924
  fixed_M_R:
    B_L: {value: 0.011205405217492248, stderr: 6.168867575985719e-05}
    B_U: {value: 0.018859293666218028, stderr: 6.160486217288868e-05}
    M_R: 229.62346245442924
    A_H_fit: 0.0001352911449766962
    A_H_paper_eq20: 0.0001691139312208703
    n_points: 15477
    r2: 0.9767121811830233
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -0.00248347)"]
checks:
  energy_balance_error_max: 0.00011615819571840326
  sigma1_error_max: 0.02851392824986254
  sigma1_rms_error_max: 0.008296356515447445
energy:
  A_H_loop: {value: 0.00014024676470512527, stderr: 2.0660517059042357e-06}
  dissipated_energy_steady: 7.867618102809345e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
