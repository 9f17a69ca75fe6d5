source: "/work/runs/paper-study/fig9a/runs/members/m0002"
hysteresis:
  B_L: {value: 0.013517328914518489, stderr: 1.0710628940481043e-05}
  B_U: {value: 0.016963449279407475, stderr: 1.0698712475616126e-05}
  M_R_fit: {value: 183.67116945784602, stderr: 0.021653670604363986}
  A_H_fit: 4.06410375919013e-05
  A_H_paper_eq20: 5.080129698987662e-05
  A_H_loop: 4.111208143196449e-05
  A_H_loop_stderr: 3.660950386370596e-08
  n_points: 85244
  r2: 0.9988834698258153
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 157, last_cycle: 1000, cycles: 844}
  M_R_eq14: 176.57531165884794
  fixed_M_R:
    B_L: {value: 0.013505527845915717, stderr: 1.646451911555744e-05}
    B_U: {value: 0.01694458373309641, stderr: 1.644606682406441e-05}
    M_R: 176.57531165884794
    A_H_fit: 4.0600148772016175e-05
    A_H_paper_eq20: 5.075018596502022e-05
    n_points: 85244
    r2: 0.9973615537545356
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
