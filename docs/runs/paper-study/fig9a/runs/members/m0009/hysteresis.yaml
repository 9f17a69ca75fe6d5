source: "/work/runs/paper-study/fig9a/runs/members/m0009"
hysteresis:
  B_L: {value: 0.031110948524592688, stderr: 1.7342274232756584e-05}
  B_U: {value: 0.044393555369860435, stderr: 1.734065886173635e-05}
  M_R_fit: {value: 26.432406740210205, stderr: 0.0007324346373548696}
  A_H_fit: 0.00010067267185927086
  A_H_paper_eq20: 0.00012584083982408856
  A_H_loop: 0.00010116482453138395
  A_H_loop_stderr: 4.023137857841632e-09
  n_points: 64236
  r2: 0.9999510569027302
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 365, last_cycle: 1000, cycles: 636}
  M_R_eq14: 26.20213453260355
  fixed_M_R:
    B_L: {value: 0.03110882183934831, stderr: 2.777982858873828e-05}
    B_U: {value: 0.0443893371984521, stderr: 2.7777234903326095e-05}
    M_R: 26.20213453260355
    A_H_fit: 0.00010066421205040056
    A_H_paper_eq20: 0.00012583026506300072
    n_points: 64236
    r2: 0.9998744128225214
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
