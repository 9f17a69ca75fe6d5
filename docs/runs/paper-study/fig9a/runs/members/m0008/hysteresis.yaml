source: "/work/runs/paper-study/fig9a/runs/members/m0008"
hysteresis:
  B_L: {value: 0.0218474012528833, stderr: 1.1367063725236376e-05}
  B_U: {value: 0.03468565031298307, stderr: 1.136584599863e-05}
  M_R_fit: {value: 27.377870993437757, stderr: 0.0005151661931868155}
  A_H_fit: 7.537740208782183e-05
  A_H_paper_eq20: 9.422175260977729e-05
  A_H_loop: 7.581052251473217e-05
  A_H_loop_stderr: 5.018232199485235e-09
  n_points: 100394
  r2: 0.9999646211269698
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 7, last_cycle: 1000, cycles: 994}
  M_R_eq14: 27.143447284716526
  fixed_M_R:
    B_L: {value: 0.02184618190255073, stderr: 2.0008431513306477e-05}
    B_U: {value: 0.034682634465785414, stderr: 2.000628526056291e-05}
    M_R: 27.143447284716526
    A_H_fit: 7.537175515778156e-05
    A_H_paper_eq20: 9.421469394722694e-05
    n_points: 100394
    r2: 0.9998903830169209
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
