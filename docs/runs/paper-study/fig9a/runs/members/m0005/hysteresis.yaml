source: "/work/runs/paper-study/fig9a/runs/members/m0005"
hysteresis:
  B_L: {value: 0.019085023991886697, stderr: 7.054631163532939e-06}
  B_U: {value: 0.023979875869622014, stderr: 7.052827069691626e-06}
  M_R_fit: {value: 89.73979643682895, stderr: 0.0034162380025443612}
  A_H_fit: 5.7419866482011636e-05
  A_H_paper_eq20: 7.177483310251454e-05
  A_H_loop: 5.748657639655324e-05
  A_H_loop_stderr: 4.714510246947806e-09
  n_points: 98778
  r2: 0.9998608758311864
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 23, last_cycle: 1000, cycles: 978}
  M_R_eq14: 87.76684193007186
  fixed_M_R:
    B_L: {value: 0.019075467037377856, stderr: 1.5015159836917137e-05}
    B_U: {value: 0.02396530045752755, stderr: 1.5011267555275862e-05}
    M_R: 87.76684193007186
    A_H_fit: 5.738768999320721e-05
    A_H_paper_eq20: 7.173461249150901e-05
    n_points: 98778
    r2: 0.9993697388181895
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
