run:
  steps: 60067000
  cycles: 1000
  wall_time_s: 1260.4967053350001
  particles: 400
  scene: fig10
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 0.001
  P0_2d: 1600
  dsigma: 0.1
  period_ts: 3000
  mu: 0.05
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8451453537127929
preparation:
  friction: 0.01
  trials: 0
steady:
  first_cycle: 8
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 102.65585468618738, stderr: 0.0023474979989319936}
  zeta: {value: 0.18618303750822054, stderr: 1.479925998899043e-05}
  M_R_kPa: {value: 164.2493674978998, stderr: 0.00375599679829119}
permanent:
  strain_rate: {value: 5.972021744920885e-09, stderr: 2.9790101102387923e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.9131278387211695, stderr: 4.153812391615489}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 5.97202e-09 +- 2.97901e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.03890951620028442, stderr: 8.043645207010141e-06}
  B_U: {value: 0.04479491330540952, stderr: 8.042164673841071e-06}
  M_R_fit: {value: 104.01502654113277, stderr: 0.0026197216542888447}
  A_H_fit: 1.3950738250948993e-05
  A_H_paper_eq20: 1.7438422813686245e-05
  A_H_loop: 1.3956881080771825e-05
  A_H_loop_stderr: 9.724380591137019e-10
  n_points: 100293
  r2: 0.9999385920369401
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 8, last_cycle: 1000, cycles: 993}
  M_R_eq14: 102.66729046473324
  fixed_M_R:
    B_L: {value: 0.03889993545043463, stderr: 1.5490437577903747e-05}
    B_U: {value: 0.04478254318207498, stderr: 1.5487559368689425e-05}
    M_R: 102.66729046473324
    A_H_fit: 1.3947079772084936e-05
    A_H_paper_eq20: 1.743384971510617e-05
    n_points: 100293
    r2: 0.9997722529031329
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00046865186923740465
  sigma1_error_max: 0.012328707096993186
  sigma1_rms_error_max: 0.0041710514420397506
energy:
  A_H_loop: {value: 1.3965978560369444e-05, stderr: 9.65745794490983e-10}
  dissipated_energy_steady: 7.2204655995240135e-06
stages:
  - "compression: prepared at friction 0.01 (equilibrium: E_kin/E_el = 7.9446e-05, wall stress errors 0.0009957, 0.000815159, unbalanced force 0.00178231), then at friction 0.05: equilibrium: E_kin/E_el = 8.94706e-05, wall stress errors 0.00119795, 0.00113131, unbalanced force 0.00181056"
  - "cyclic: cycles done"
warnings: []
