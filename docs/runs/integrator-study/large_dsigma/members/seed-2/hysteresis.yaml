source: "/work/runs/integrator-study/large_dsigma/members/seed-2"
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
