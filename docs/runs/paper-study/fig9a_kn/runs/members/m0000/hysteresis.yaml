source: "/work/runs/paper-study/fig9a_kn/runs/members/m0000"
hysteresis:
  B_L: {value: 0.023063512217628476, stderr: 1.0863438136632792e-05}
  B_U: {value: 0.03554219143509039, stderr: 1.0861920073151327e-05}
  M_R_fit: {value: 27.057847066011657, stderr: 0.00048087551709992003}
  A_H_fit: 7.814093820362516e-05
  A_H_paper_eq20: 9.767617275453147e-05
  A_H_loop: 7.853402850969928e-05
  A_H_loop_stderr: 5.814706584990132e-09
  n_points: 100394
  r2: 0.9999684477708933
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 7, last_cycle: 1000, cycles: 994}
  M_R_eq14: 26.87285774041822
  fixed_M_R:
    B_L: {value: 0.02306191491846779, stderr: 1.7157566061564798e-05}
    B_U: {value: 0.035539101778782445, stderr: 1.7155165063246323e-05}
    M_R: 26.87285774041822
    A_H_fit: 7.8134688929667e-05
    A_H_paper_eq20: 9.766836116208376e-05
    n_points: 100394
    r2: 0.9999212933906264
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
