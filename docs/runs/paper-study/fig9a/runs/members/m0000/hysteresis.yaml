source: "/work/runs/paper-study/fig9a/runs/members/m0000"
hysteresis:
  B_L: {value: 0.007589486340181975, stderr: 5.488415976584163e-06}
  B_U: {value: 0.008720460768423114, stderr: 5.485056061208222e-06}
  M_R_fit: {value: 359.411191713472, stderr: 0.042287223681554756}
  A_H_fit: 2.1746596144806786e-05
  A_H_paper_eq20: 2.7183245181008485e-05
  A_H_loop: 2.21194822190362e-05
  A_H_loop_stderr: 4.905841997090278e-08
  n_points: 98777
  r2: 0.9987199821492673
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 23, last_cycle: 1000, cycles: 978}
  M_R_eq14: 341.7152390547788
  fixed_M_R:
    B_L: {value: 0.00757493377549564, stderr: 9.444463142870988e-06}
    B_U: {value: 0.008699069456533873, stderr: 9.43848214486845e-06}
    M_R: 341.7152390547788
    A_H_fit: 2.1698670976039356e-05
    A_H_paper_eq20: 2.7123338720049192e-05
    n_points: 98777
    r2: 0.9962094982904487
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
