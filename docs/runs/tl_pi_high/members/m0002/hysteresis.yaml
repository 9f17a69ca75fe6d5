source: "/work/runs/tl_pi_high/members/m0002"
hysteresis:
  B_L: {value: 0.0424678039791, stderr: 1.8804358208052482e-05}
  B_U: {value: 0.06170617362180114, stderr: 1.8802871339228404e-05}
  M_R_fit: {value: 32.208974324681044, stderr: 0.0011783308872151377}
  A_H_fit: 0.00013889863680120154
  A_H_paper_eq20: 0.00017362329600150196
  A_H_loop: 0.00013936907049944035
  A_H_loop_stderr: 1.3026708289621286e-09
  n_points: 88779
  r2: 0.9998837093877023
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 122, last_cycle: 1000, cycles: 879}
  M_R_eq14: 31.761400176454476
  fixed_M_R:
    B_L: {value: 0.042463106241512484, stderr: 3.073387402184193e-05}
    B_U: {value: 0.061696493547399735, stderr: 3.073142289632344e-05}
    M_R: 31.761400176454476
    A_H_fit: 0.0001388794663852163
    A_H_paper_eq20: 0.0001735993329815204
    n_points: 88779
    r2: 0.9996893528924123
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
