source: "/work/runs/tl_pi_low/members/m0002"
hysteresis:
  B_L: {value: 0.02691558409278896, stderr: 1.2387600208355285e-05}
  B_U: {value: 0.03684987265785471, stderr: 1.2387440176994604e-05}
  M_R_fit: {value: 38.50686537424353, stderr: 0.000554963412228553}
  A_H_fit: 1.062757612510728e-05
  A_H_paper_eq20: 1.3284470156384099e-05
  A_H_loop: 1.0580167112867634e-05
  A_H_loop_stderr: 2.4223006004743416e-10
  n_points: 97869
  r2: 0.9999797300667951
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 32, last_cycle: 1000, cycles: 969}
  M_R_eq14: 38.29099512779835
  fixed_M_R:
    B_L: {value: 0.026914493711955527, stderr: 1.9833744507197193e-05}
    B_U: {value: 0.03684762989483314, stderr: 1.983348665927165e-05}
    M_R: 38.29099512779835
    A_H_fit: 1.0627020601131444e-05
    A_H_paper_eq20: 1.3283775751414306e-05
    n_points: 97869
    r2: 0.9999480372837679
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
