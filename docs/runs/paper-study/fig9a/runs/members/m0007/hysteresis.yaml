source: "/work/runs/paper-study/fig9a/runs/members/m0007"
hysteresis:
  B_L: {value: 0.024988063315530246, stderr: 9.450298695109897e-06}
  B_U: {value: 0.03161353815113081, stderr: 9.449135762611347e-06}
  M_R_fit: {value: 54.46533566868303, stderr: 0.0016920801401131263}
  A_H_fit: 7.546880195554809e-05
  A_H_paper_eq20: 9.43360024444351e-05
  A_H_loop: 7.56979782684552e-05
  A_H_loop_stderr: 5.1112720057089624e-09
  n_points: 99283
  r2: 0.9999058820586164
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 1000, cycles: 983}
  M_R_eq14: 53.67165140798772
  fixed_M_R:
    B_L: {value: 0.024983967122538468, stderr: 1.71207090638885e-05}
    B_U: {value: 0.03160702059266361, stderr: 1.7118591352437553e-05}
    M_R: 53.67165140798772
    A_H_fit: 7.545465028693613e-05
    A_H_paper_eq20: 9.431831285867015e-05
    n_points: 99283
    r2: 0.9996910916999011
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
