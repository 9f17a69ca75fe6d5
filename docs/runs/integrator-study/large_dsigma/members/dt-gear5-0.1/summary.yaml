run:
  steps: 26930500
  cycles: 100
  wall_time_s: 330.451986488
  particles: 400
  scene: integrator-large-dsigma/dt-gear5-0.1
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
  M_R: {value: 199.1268430252519, stderr: 1.9216475028645237}
  zeta: {value: 0.5999466103410718, stderr: 0.004015935433950991}
  M_R_kPa: {value: 39.825368605050386, stderr: 0.38432950057290477}
permanent:
  strain_rate: {value: 0.0001294105245410872, stderr: 5.496143093811645e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 0.29618651909807503, stderr: 0.4422577764721168}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000129411 +- 5.49614e-06 per cycle, but whether it is steady is not resolved (decay exponent 0.296187 +- 0.442258 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.016659676403645025, stderr: 0.0001506081928499355}
  B_U: {value: 0.02772807663691556, stderr: 0.00015112607613118435}
  M_R_fit: {value: 212.32052782180878, stderr: 0.6049307343521164}
  A_H_fit: 0.0001997448886825226
  A_H_paper_eq20: 0.0002496811108531533
  A_H_loop: 0.00022764965844585924
  A_H_loop_stderr: 6.5193957036330936e-06
  n_points: 16765
  r2: 0.9075526158006633
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 191.7377759373206
  fixed_M_R:
    B_L: {value: 0.016720941332967892, stderr: 0.00015684236800507317}
    B_U: {value: 0.027720733483310507, stderr: 0.0001573907306217943}
    M_R: 191.7377759373206
    A_H_fit: 0.0001999875366732528
    A_H_paper_eq20: 0.00024998442084156594
    n_points: 16765
    r2: 0.8997231349169139
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -4.19605e-05)"]
checks:
  energy_balance_error_max: 3.00550126766139e-05
  sigma1_error_max: 0.18228479929550012
  sigma1_rms_error_max: 0.02092119194301829
energy:
  A_H_loop: {value: 0.00022774179455501664, stderr: 6.5427740142805655e-06}
  dissipated_energy_steady: 0.00014496347320153692
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
