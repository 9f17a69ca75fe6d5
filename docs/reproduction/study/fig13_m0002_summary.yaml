run:
  steps: 6164200
  cycles: 100
  wall_time_s: 670.156025729
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.05
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8410329460230416
steady:
  first_cycle: 3
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 180.41962281420015, stderr: 0.03082132480739214}
  zeta: {value: 0.038884281533288885, stderr: 6.393021444831077e-05}
  M_R_kPa: {value: 216.50354737704018, stderr: 0.036985589768870564}
permanent:
  strain_rate: {value: 1.010083707514952e-09, stderr: 4.6783982401057215e-09}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 4.545397094449909, stderr: 73.92533115469993}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: shakedown
  note: strain rate 1.01008e-09 +- 4.6784e-09 per cycle over cycles 68-100 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.002074420321160419, stderr: 1.7790488052549398e-05}
  B_U: {value: 0.003817124621145482, stderr: 1.778954409872008e-05}
  M_R_fit: {value: 181.05692315601968, stderr: 0.00877795944582302}
  A_H_fit: 1.2274051963137296e-07
  A_H_paper_eq20: 1.534256495392162e-07
  A_H_loop: 1.228132225880604e-07
  A_H_loop_stderr: 3.132098978263681e-10
  n_points: 9898
  r2: 0.9999767432189386
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 3, last_cycle: 100, cycles: 98}
  M_R_eq14: 180.4132790485402
  fixed_M_R:
    B_L: {value: 0.0020743540126465683, stderr: 2.2128181270334987e-05}
    B_U: {value: 0.0038164102385968624, stderr: 2.2127003894410117e-05}
    M_R: 180.4132790485402
    A_H_fit: 1.2272425523423815e-07
    A_H_paper_eq20: 1.534053190427977e-07
    n_points: 9898
    r2: 0.9999640160189194
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0060290910338812636
  sigma1_error_max: 0.002935153030428239
  sigma1_rms_error_max: 0.00039347942782315626
energy:
  A_H_loop: {value: 1.2315225131031494e-07, stderr: 2.7801909924632996e-10}
  dissipated_energy_steady: 9.24702315560681e-08
stages:
  - "compression: equilibrium: E_kin/E_el = 2.23699e-05, wall stress errors 0.000135627, 0.000143108, unbalanced force 0.00197335"
  - "cyclic: cycles done"
warnings: []
