source: "/work/runs/paper-study/fig10/runs/members/m0001"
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
