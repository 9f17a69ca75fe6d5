source: "/work/runs/paper-study/fig9a/runs/members/m0006"
hysteresis:
  B_L: {value: 0.020340282068409096, stderr: 7.40108145121017e-06}
  B_U: {value: 0.032301608894547446, stderr: 7.399657911893038e-06}
  M_R_fit: {value: 50.22062306234543, stderr: 0.0011261761770428788}
  A_H_fit: 7.018918795060872e-05
  A_H_paper_eq20: 8.773648493826092e-05
  A_H_loop: 7.035306910961812e-05
  A_H_loop_stderr: 7.635361533631974e-09
  n_points: 99586
  r2: 0.9999506022534306
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 15, last_cycle: 1000, cycles: 986}
  M_R_eq14: 49.86524694323534
  fixed_M_R:
    B_L: {value: 0.02033859988152895, stderr: 1.0503886961059147e-05}
    B_U: {value: 0.03229838152465015, stderr: 1.0501859417838263e-05}
    M_R: 49.86524694323534
    A_H_fit: 7.018264187490547e-05
    A_H_paper_eq20: 8.772830234363186e-05
    n_points: 99586
    r2: 0.9999005003777043
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
