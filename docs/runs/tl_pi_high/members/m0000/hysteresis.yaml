source: "/work/runs/tl_pi_high/members/m0000"
hysteresis:
  B_L: {value: 0.030548173877332035, stderr: 9.183407376857538e-06}
  B_U: {value: 0.04332344757732114, stderr: 9.182975153413233e-06}
  M_R_fit: {value: 36.352897738138736, stderr: 0.0005499506617659673}
  A_H_fit: 4.1552787068242406e-05
  A_H_paper_eq20: 5.194098383530301e-05
  A_H_loop: 4.167552470997056e-05
  A_H_loop_stderr: 2.356095656400426e-09
  n_points: 95142
  r2: 0.9999783944832539
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 59, last_cycle: 1000, cycles: 942}
  M_R_eq14: 36.03065555503733
  fixed_M_R:
    B_L: {value: 0.03054663334423757, stderr: 1.9853064915308556e-05}
    B_U: {value: 0.043319582199870026, stderr: 1.9852126284204355e-05}
    M_R: 36.03065555503733
    A_H_fit: 4.1549746243560515e-05
    A_H_paper_eq20: 5.193718280445064e-05
    n_points: 95142
    r2: 0.9998990243441117
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
