source: "/work/runs/paper-study/fig9a/runs/members/m0001"
hysteresis:
  B_L: {value: 0.009813026197480678, stderr: 6.667169898937135e-05}
  B_U: {value: 0.017317702962195643, stderr: 6.662835684309564e-05}
  M_R_fit: {value: 289.5610074943292, stderr: 0.33234342608145634}
  A_H_fit: 3.61743055462351e-05
  A_H_paper_eq20: 4.521788193279387e-05
  A_H_loop: 3.784980821445507e-05
  A_H_loop_stderr: 8.142461434909456e-07
  n_points: 99989
  r2: 0.8943458257063114
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 11, last_cycle: 1000, cycles: 990}
  M_R_eq14: 276.82920272212243
  fixed_M_R:
    B_L: {value: 0.009799728217734546, stderr: 6.72037440425447e-05}
    B_U: {value: 0.01729473528978476, stderr: 6.715840288304589e-05}
    M_R: 276.82920272212243
    A_H_fit: 3.6125951343359075e-05
    A_H_paper_eq20: 4.515743917919885e-05
    n_points: 99989
    r2: 0.8926491080288981
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
