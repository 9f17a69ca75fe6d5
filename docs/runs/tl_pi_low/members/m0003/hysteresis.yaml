source: "/work/runs/tl_pi_low/members/m0003"
hysteresis:
  B_L: {value: 0.021915792161041184, stderr: 7.6095303516600075e-06}
  B_U: {value: 0.028395696259048402, stderr: 7.609423827797422e-06}
  M_R_fit: {value: 38.120265165850434, stderr: 0.000334062545799849}
  A_H_fit: 8.385248070014932e-06
  A_H_paper_eq20: 1.0481560087518665e-05
  A_H_loop: 8.470946751524155e-06
  A_H_loop_stderr: 6.972356448774156e-10
  n_points: 100495
  r2: 0.999992295220942
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 6, last_cycle: 1000, cycles: 995}
  M_R_eq14: 38.02822864186987
  fixed_M_R:
    B_L: {value: 0.021915490212560285, stderr: 1.0092220060875144e-05}
    B_U: {value: 0.02839500415930613, stderr: 1.0092078339351752e-05}
    M_R: 38.02822864186987
    A_H_fit: 8.38508239531107e-06
    A_H_paper_eq20: 1.0481352994138838e-05
    n_points: 100495
    r2: 0.999986447411989
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
