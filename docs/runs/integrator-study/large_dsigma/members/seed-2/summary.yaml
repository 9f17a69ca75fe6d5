run:
  steps: 4249000
  cycles: 100
  wall_time_s: 57.301941415
  particles: 400
  scene: integrator-large-dsigma/seed-2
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
  solid_fraction_start: 0.8166546118098323
steady:
  first_cycle: 52
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 151.7809719194892, stderr: 2.051401402288803}
  zeta: {value: 0.757681938573861, stderr: 0.004265434580998556}
  M_R_kPa: {value: 30.35619438389784, stderr: 0.4102802804577606}
permanent:
  strain_rate: {value: 4.305519541363384e-05, stderr: 1.2510603367890318e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 5.671753094765847, stderr: 0.49570461943688354}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: decaying
  note: "the strain rate is still falling (rate ~ N^-alpha, decay exponent 5.67175 +- 0.495705 over cycles 35-100 (tolerance 0.2)): post-compaction is not over, the rate 4.30552e-05 per cycle over cycles 68-100 is not a steady rate; run more cycles"
hysteresis:
  B_L: {value: 0.02373924052540509, stderr: 0.0001788017649785661}
  B_U: {value: 0.027069486385438137, stderr: 0.0001806843792294542}
  M_R_fit: {value: 171.3964529948467, stderr: 0.4786488898574624}
  A_H_fit: 0.00022863927109879453
  A_H_paper_eq20: 0.0002857990888734931
  A_H_loop: 0.0002703105025277637
  A_H_loop_stderr: 9.12242124614744e-06
  n_points: 9848
  r2: 0.9451935276783325
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 52, last_cycle: 100, cycles: 49}
  M_R_eq14: 145.23301391615965
  fixed_M_R:
    B_L: {value: 0.02374035256056639, stderr: 0.00021325710964268898}
    B_U: {value: 0.02690716171173302, stderr: 0.00021548160740662012}
    M_R: 145.23301391615965
    A_H_fit: 0.00022791381422534733
    A_H_paper_eq20: 0.00028489226778168417
    n_points: 9848
    r2: 0.9220278699111295
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -0.000984285)", "cycle 2 left out: it recovers no strain on unloading (gamma_R = -0.00137441)", "cycle 12 left out: it recovers no strain on unloading (gamma_R = -0.00603551)", "cycle 14 left out: it recovers no strain on unloading (gamma_R = -0.000284179)"]
checks:
  energy_balance_error_max: 0.00020050325656583383
  sigma1_error_max: 0.15418982336619835
  sigma1_rms_error_max: 0.039683182286289
energy:
  A_H_loop: {value: 0.0002703222990971454, stderr: 9.118755999546019e-06}
  dissipated_energy_steady: 0.00014889062262630397
stages:
  - "compression: equilibrium: E_kin/E_el = 9.97538e-05, wall stress errors 0.000148931, 0.000689377, unbalanced force 0.00160604"
  - "cyclic: cycles done"
warnings: []
