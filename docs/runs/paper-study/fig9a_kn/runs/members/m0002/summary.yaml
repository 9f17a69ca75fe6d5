run:
  steps: 60384400
  cycles: 1000
  wall_time_s: 980.50468828
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 1600
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1.6e+07
  thickness: 1
  solid_fraction_start: 0.8212669655688604
steady:
  first_cycle: 134
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 356.93433976209116, stderr: 0.03330180026434817}
  zeta: {value: 0.2911256469099086, stderr: 4.978596124014115e-05}
  M_R_kPa: {value: 571.0949436193458, stderr: 0.05328288042295707}
permanent:
  strain_rate: {value: 1.1010602413068264e-07, stderr: 7.553941548809475e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 1.7029008366401293, stderr: 0.14401731312389005}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: decaying
  note: "the strain rate is still falling (rate ~ N^-alpha, decay exponent 1.7029 +- 0.144017 over cycles 341-1000 (tolerance 0.2)): post-compaction is not over, the rate 1.10106e-07 per cycle over cycles 668-1000 is not a steady rate; run more cycles"
hysteresis:
  B_L: {value: 0.007108677935300775, stderr: 5.315061843264516e-06}
  B_U: {value: 0.008708107736679776, stderr: 5.307443775911323e-06}
  M_R_fit: {value: 375.3749083939906, stderr: 0.044702507864792664}
  A_H_fit: 2.108904756264074e-05
  A_H_paper_eq20: 2.636130945330092e-05
  A_H_loop: 2.1353508262327296e-05
  A_H_loop_stderr: 5.3798527145978355e-09
  n_points: 87567
  r2: 0.9988417703461607
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 134, last_cycle: 1000, cycles: 867}
  M_R_eq14: 357.3900078292973
  fixed_M_R:
    B_L: {value: 0.007089498170887135, stderr: 9.265606653215473e-06}
    B_U: {value: 0.008682178442706657, stderr: 9.252045264390384e-06}
    M_R: 357.3900078292973
    A_H_fit: 2.1028902151458395e-05
    A_H_paper_eq20: 2.6286127689322995e-05
    n_points: 87567
    r2: 0.9964798401442025
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0003165064921448058
  sigma1_error_max: 0.011955773356564947
  sigma1_rms_error_max: 0.004058282033986108
energy:
  A_H_loop: {value: 2.1366469956685748e-05, stderr: 5.401028157763663e-09}
  dissipated_energy_steady: 1.120887627268945e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 9.54425e-05, wall stress errors 0.000333944, 0.0002896, unbalanced force 0.00177321"
  - "cyclic: cycles done"
warnings: []
