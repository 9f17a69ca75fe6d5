run:
  steps: 6160200
  cycles: 100
  wall_time_s: 599.588574639
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.1
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8420630261387684
steady:
  first_cycle: 5
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 123.50427616865981, stderr: 0.01643447663718663}
  zeta: {value: 0.1982592748150325, stderr: 8.094086953111269e-05}
  M_R_kPa: {value: 148.20513140239177, stderr: 0.019721371964623955}
permanent:
  strain_rate: {value: 2.3220911743035795e-08, stderr: 1.1295703013222332e-08}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -3.9999999999999503, stderr: 13.303472376146738}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 2.32209e-08 +- 1.12957e-08 per cycle, but whether it is steady is not resolved (decay exponent -4 +- 13.3035 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.014430266242983799, stderr: 1.5910483164911456e-05}
  B_U: {value: 0.016168097884544628, stderr: 1.5905372939778585e-05}
  M_R_fit: {value: 123.99190831871891, stderr: 0.0073395218120052}
  A_H_fit: 5.099727354588072e-06
  A_H_paper_eq20: 6.3746591932350896e-06
  A_H_loop: 5.123023890435825e-06
  A_H_loop_stderr: 3.877890970530254e-09
  n_points: 9696
  r2: 0.9999662654484723
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 5, last_cycle: 100, cycles: 96}
  M_R_eq14: 123.52172724891828
  fixed_M_R:
    B_L: {value: 0.014428861909020237, stderr: 1.9002643005387303e-05}
    B_U: {value: 0.01616629904979783, stderr: 1.8996528136807768e-05}
    M_R: 123.52172724891828
    A_H_fit: 5.099193493136346e-06
    A_H_paper_eq20: 6.373991866420433e-06
    n_points: 9696
    r2: 0.9999518737697961
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0009873145192856388
  sigma1_error_max: 0.0013719508344276488
  sigma1_rms_error_max: 0.00039991830953454044
energy:
  A_H_loop: {value: 5.126235886874994e-06, stderr: 3.5063169909714967e-09}
  dissipated_energy_steady: 2.8473750225331063e-06
stages:
  - "compression: equilibrium: E_kin/E_el = 2.59099e-05, wall stress errors 0.000350873, 0.000779336, unbalanced force 0.00199179"
  - "cyclic: cycles done"
warnings: []
