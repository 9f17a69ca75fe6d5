source: "/work/runs/integrator-study/large_dsigma/members/t0-x2"
hysteresis:
  B_L: {value: 0.01122103593244732, stderr: 5.625582669678809e-05}
  B_U: {value: 0.018881630556909147, stderr: 5.6180119252491895e-05}
  M_R_fit: {value: 245.73008033522746, stderr: 0.3078540858959551}
  A_H_fit: 0.00013546199920210408
  A_H_paper_eq20: 0.00016932749900263014
  A_H_loop: 0.000140231595284635
  A_H_loop_stderr: 2.0663935446950097e-06
  n_points: 15477
  r2: 0.9806351481006698
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 24, last_cycle: 100, cycles: 77}
  M_R_eq14: 229.62346245442924
  fixed_M_R:
    B_L: {value: 0.011205405217492248, stderr: 6.168867575985719e-05}
    B_U: {value: 0.018859293666218028, stderr: 6.160486217288868e-05}
    M_R: 229.62346245442924
    A_H_fit: 0.0001352911449766962
    A_H_paper_eq20: 0.0001691139312208703
    n_points: 15477
    r2: 0.9767121811830233
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -0.00248347)"]
