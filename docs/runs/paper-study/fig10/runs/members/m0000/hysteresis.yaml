source: "/work/runs/paper-study/fig10/runs/members/m0000"
hysteresis:
  B_L: {value: 0.04241812430754964, stderr: 1.5122433054625417e-05}
  B_U: {value: 0.048560776958543606, stderr: 1.5119948287275668e-05}
  M_R_fit: {value: 94.90247789747237, stderr: 0.004099205077262859}
  A_H_fit: 1.516315021101554e-05
  A_H_paper_eq20: 1.8953937763769432e-05
  A_H_loop: 1.5238695106546399e-05
  A_H_loop_stderr: 9.98915617520785e-10
  n_points: 99687
  r2: 0.9998204105295388
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 14, last_cycle: 1000, cycles: 987}
  M_R_eq14: 92.73428750523902
  fixed_M_R:
    B_L: {value: 0.0423987936321673, stderr: 3.0014286971516243e-05}
    B_U: {value: 0.048533985954148956, stderr: 3.000927821924257e-05}
    M_R: 92.73428750523902
    A_H_fit: 1.5155463264386049e-05
    A_H_paper_eq20: 1.894432908048256e-05
    n_points: 99687
    r2: 0.9992925424781194
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
