source: "/work/runs/paper-study/fig9a/runs/members/m0003"
hysteresis:
  B_L: {value: 0.011281333926193878, stderr: 4.472443574267482e-06}
  B_U: {value: 0.013150439636568367, stderr: 4.469655553632646e-06}
  M_R_fit: {value: 204.2887052681555, stderr: 0.011192937595728964}
  A_H_fit: 3.2575698083683e-05
  A_H_paper_eq20: 4.0719622604603745e-05
  A_H_loop: 3.257664886659539e-05
  A_H_loop_stderr: 3.4505025562967495e-09
  n_points: 95748
  r2: 0.9997259383149475
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 53, last_cycle: 1000, cycles: 948}
  M_R_eq14: 199.40451490477795
  fixed_M_R:
    B_L: {value: 0.011271578961435859, stderr: 7.858358533563151e-06}
    B_U: {value: 0.013138317796068487, stderr: 7.853408767272785e-06}
    M_R: 199.40451490477795
    A_H_fit: 3.2546529010005794e-05
    A_H_paper_eq20: 4.068316126250725e-05
    n_points: 95748
    r2: 0.9991538699168444
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
