run:
  steps: 6930500
  cycles: 100
  wall_time_s: 90.813451791
  particles: 400
  scene: integrator-large-dsigma/dt-gear5-0.4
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
  M_R: {value: 198.54461573786554, stderr: 1.8350957320125867}
  zeta: {value: 0.6115621590574468, stderr: 0.013626312628594648}
  M_R_kPa: {value: 39.70892314757311, stderr: 0.36701914640251737}
permanent:
  strain_rate: {value: 0.00015683180973252503, stderr: 5.206546779109397e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -0.2257589295969263, stderr: 0.41013178892446234}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000156832 +- 5.20655e-06 per cycle, but whether it is steady is not resolved (decay exponent -0.225759 +- 0.410132 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.017024725650760325, stderr: 0.00013178339456383466}
  B_U: {value: 0.026647482606454265, stderr: 0.00013174837976623392}
  M_R_fit: {value: 212.3255706534805, stderr: 0.5297190913432782}
  A_H_fit: 0.0001965249371574656
  A_H_paper_eq20: 0.000245656171446832
  A_H_loop: 0.00022470541028664213
  A_H_loop_stderr: 5.368520665056954e-06
  n_points: 16766
  r2: 0.9272747980264827
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 190.7220039187218
  fixed_M_R:
    B_L: {value: 0.01708237407713321, stderr: 0.0001396407903114414}
    B_U: {value: 0.02663282435168123, stderr: 0.00013960974882220437}
    M_R: 190.7220039187218
    A_H_fit: 0.00019671839292966496
    A_H_paper_eq20: 0.0002458979911620812
    n_points: 16766
    r2: 0.9183315380566094
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -5.59257e-05)"]
checks:
  energy_balance_error_max: 0.00010163805881444231
  sigma1_error_max: 0.17493808875031824
  sigma1_rms_error_max: 0.01789417037687396
energy:
  A_H_loop: {value: 0.00022464277050052216, stderr: 5.377468566276611e-06}
  dissipated_energy_steady: 0.0001405067418021228
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
