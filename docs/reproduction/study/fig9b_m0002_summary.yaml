run:
  steps: 60114400
  cycles: 1000
  wall_time_s: 3840.619040821
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.1
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8765645200662843
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 119
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 36.70367180863947, stderr: 0.0003946889896956915}
  zeta: {value: 0.11723638175397266, stderr: 3.978977222627714e-06}
  M_R_kPa: {value: 352.3552493629389, stderr: 0.003789014301078638}
permanent:
  strain_rate: {value: 3.8191079019120885e-08, stderr: 8.365189049654158e-11}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.08373078903339526, stderr: 0.14011010437825128}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 3.81911e-08 +- 8.36519e-11 per cycle, but whether it is steady is not resolved (decay exponent 0.0837308 +- 0.14011 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.017954876191592212, stderr: 9.352976590599209e-06}
  B_U: {value: 0.02620991666891619, stderr: 9.35301051836918e-06}
  M_R_fit: {value: 36.92336610828793, stderr: 0.0003852091417866536}
  A_H_fit: 7.360798810084734e-06
  A_H_paper_eq20: 9.200998512605917e-06
  A_H_loop: 7.40832162430897e-06
  A_H_loop_stderr: 6.495860373883336e-10
  n_points: 89082
  r2: 0.9999903163788817
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 119, last_cycle: 1000, cycles: 882}
  M_R_eq14: 36.70324360402348
  fixed_M_R:
    B_L: {value: 0.017954321841479427, stderr: 2.029785034434214e-05}
    B_U: {value: 0.02620800381172538, stderr: 2.0297922797787717e-05}
    M_R: 36.70324360402348
    A_H_fit: 7.360387608867468e-06
    A_H_paper_eq20: 9.200484511084334e-06
    n_points: 89082
    r2: 0.9999543917859319
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0025419949481696974
  sigma1_error_max: 0.01289892155969441
  sigma1_rms_error_max: 0.005410508253090833
energy:
  A_H_loop: {value: 7.413054888985047e-06, stderr: 6.212874953452045e-10}
  dissipated_energy_steady: 3.988645938736019e-06
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.22818e-05, wall stress errors 0.00109977, 0.00107958, unbalanced force 0.00197127), then at friction 0.1: equilibrium: E_kin/E_el = 6.7278e-05, wall stress errors 0.00100686, 0.00107186, unbalanced force 0.00193568"
  - "cyclic: cycles done"
warnings: []
