run:
  steps: 1263800
  cycles: 100
  wall_time_s: 19.686909185
  particles: 400
  scene: integrator-large-dsigma/dt-verlet-0.4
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
  first_cycle: 21
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 199.15334596209647, stderr: 1.537919767598982}
  zeta: {value: 0.6018237250698372, stderr: 0.004398281557624651}
  M_R_kPa: {value: 39.83066919241929, stderr: 0.3075839535197964}
permanent:
  strain_rate: {value: 0.00014436984301574197, stderr: 3.835037899150227e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 0.23183424635463265, stderr: 0.30957861383628765}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.00014437 +- 3.83504e-06 per cycle, but whether it is steady is not resolved (decay exponent 0.231834 +- 0.309579 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.016563554788361228, stderr: 0.00011827846417901138}
  B_U: {value: 0.02693933495062827, stderr: 0.00011829791171011487}
  M_R_fit: {value: 212.61390410411596, stderr: 0.47731390039442645}
  A_H_fit: 0.0001957630038254527
  A_H_paper_eq20: 0.0002447037547818159
  A_H_loop: 0.00022158993547837985
  A_H_loop_stderr: 4.297051539621105e-06
  n_points: 16079
  r2: 0.94244304840201
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 21, last_cycle: 100, cycles: 80}
  M_R_eq14: 192.26012711428658
  fixed_M_R:
    B_L: {value: 0.016606298713597825, stderr: 0.0001261865456643498}
    B_U: {value: 0.02693606439217165, stderr: 0.00012621097793555496}
    M_R: 192.26012711428658
    A_H_fit: 0.0001959406339759626
    A_H_paper_eq20: 0.00024492579246995327
    n_points: 16079
    r2: 0.9344813326823108
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.70781e-05)"]
checks:
  energy_balance_error_max: 0.0007695378017506457
  sigma1_error_max: 0.1974966010163517
  sigma1_rms_error_max: 0.02071316821016947
energy:
  A_H_loop: {value: 0.0002216189905602501, stderr: 4.298299506514995e-06}
  dissipated_energy_steady: 0.00013882342902110987
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
