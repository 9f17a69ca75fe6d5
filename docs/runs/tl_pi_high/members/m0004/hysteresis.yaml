source: "/work/runs/tl_pi_high/members/m0004"
hysteresis:
  B_L: {value: 0.04862363617270567, stderr: 2.055023193609738e-05}
  B_U: {value: 0.06177020056423103, stderr: 2.0545184960579317e-05}
  M_R_fit: {value: 30.454178354763442, stderr: 0.0017270352426661528}
  A_H_fit: 0.0004967722653162151
  A_H_paper_eq20: 0.0006209653316452689
  A_H_loop: 0.0004960044069846596
  A_H_loop_stderr: 2.080845701608178e-09
  n_points: 87567
  r2: 0.9997313660689424
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 134, last_cycle: 1000, cycles: 867}
  M_R_eq14: 29.888662162040376
  fixed_M_R:
    B_L: {value: 0.04861532060517483, stderr: 3.097060889033997e-05}
    B_U: {value: 0.06175755617450171, stderr: 3.096297284681937e-05}
    M_R: 29.888662162040376
    A_H_fit: 0.0004966779455085445
    A_H_paper_eq20: 0.0006208474318856804
    n_points: 87567
    r2: 0.9993898557851348
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
