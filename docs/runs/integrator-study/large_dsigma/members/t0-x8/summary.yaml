run:
  steps: 32263800
  cycles: 100
  wall_time_s: 390.338700987
  particles: 400
  scene: integrator-large-dsigma/t0-x8
  program: ratchet 0.1.0
loading:
  P0: 0.2
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 200
  dsigma: 0.3
  period_ts: 16000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.819523832010979
steady:
  first_cycle: 42
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 257.9090166531974, stderr: 1.297899431326864}
  zeta: {value: 0.4881896620850458, stderr: 0.002514770200266222}
  M_R_kPa: {value: 51.58180333063948, stderr: 0.2595798862653728}
permanent:
  strain_rate: {value: 4.179087885127453e-05, stderr: 3.663076833097915e-07}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 0.5979559000615375, stderr: 0.2884281409321097}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 4.17909e-05 +- 3.66308e-07 per cycle, but whether it is steady is not resolved (decay exponent 0.597956 +- 0.288428 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.009707083657339922, stderr: 3.2088033428576844e-05}
  B_U: {value: 0.0144211689343877, stderr: 3.208233901879622e-05}
  M_R_fit: {value: 267.32740759279864, stderr: 0.20968358373389454}
  A_H_fit: 0.00010857713666277429
  A_H_paper_eq20: 0.00013572142082846788
  A_H_loop: 0.00011007874789711192
  A_H_loop_stderr: 8.459961839056637e-07
  n_points: 11859
  r2: 0.9938271120176057
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 42, last_cycle: 100, cycles: 59}
  M_R_eq14: 257.4957706674202
  fixed_M_R:
    B_L: {value: 0.009706619635147231, stderr: 3.514718253238553e-05}
    B_U: {value: 0.014420516907040134, stderr: 3.51409437276733e-05}
    M_R: 257.4957706674202
    A_H_fit: 0.00010857211443984314
    A_H_paper_eq20: 0.00013571514304980392
    n_points: 11859
    r2: 0.9925933828839132
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 3.162052885609355e-05
  sigma1_error_max: 0.01228385296371759
  sigma1_rms_error_max: 0.0027123994869037555
energy:
  A_H_loop: {value: 0.00011009568373537628, stderr: 8.461975528979513e-07}
  dissipated_energy_steady: 6.034351297340135e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
