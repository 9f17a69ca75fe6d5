source: "/work/runs/integrator-study/large_dsigma/members/dt-gear5-0.4"
hysteresis:
  B_L: {value: 0.017024725650760325, stderr: 0.00013178339456383466}
  B_U: {value: 0.026647482606454265, stderr: 0.00013174837976623392}
  M_R_fit: {value: 212.3255706534805, stderr: 0.5297190913432782}
  A_H_fit: 0.0001965249371574656
  A_H_paper_eq20: 0.000245656171446832
  A_H_loop: 0.00022470541028664213
  A_H_loop_stderr: 5.368520665056954e-06
  n_points: 16766
  r2: 0.9272747980264827
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 190.7220039187218
  fixed_M_R:
    B_L: {value: 0.01708237407713321, stderr: 0.0001396407903114414}
    B_U: {value: 0.02663282435168123, stderr: 0.00013960974882220437}
    M_R: 190.7220039187218
    A_H_fit: 0.00019671839292966496
    A_H_paper_eq20: 0.0002458979911620812
    n_points: 16766
    r2: 0.9183315380566094
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -5.59257e-05)"]
