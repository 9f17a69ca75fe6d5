source: "/work/runs/tl_pi_high/members/m0005"
hysteresis:
  B_L: {value: 0.04390562131852823, stderr: 1.3749159600632667e-05}
  B_U: {value: 0.05995169496919241, stderr: 1.3747640018442546e-05}
  M_R_fit: {value: 28.77572960509479, stderr: 0.0010312456509724997}
  A_H_fit: 0.00046735792329474275
  A_H_paper_eq20: 0.0005841974041184286
  A_H_loop: 0.00046980697115893053
  A_H_loop_stderr: 8.483873256228938e-09
  n_points: 92617
  r2: 0.9998854552733397
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 84, last_cycle: 1000, cycles: 917}
  M_R_eq14: 28.326324730223178
  fixed_M_R:
    B_L: {value: 0.043898200704657706, stderr: 2.4270728464401708e-05}
    B_U: {value: 0.059940122875532104, stderr: 2.4268020185767607e-05}
    M_R: 28.326324730223178
    A_H_fit: 0.0004672724561108541
    A_H_paper_eq20: 0.0005840905701385675
    n_points: 92617
    r2: 0.9996430612064884
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
