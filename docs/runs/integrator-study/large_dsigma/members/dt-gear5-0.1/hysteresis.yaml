source: "/work/runs/integrator-study/large_dsigma/members/dt-gear5-0.1"
hysteresis:
  B_L: {value: 0.016659676403645025, stderr: 0.0001506081928499355}
  B_U: {value: 0.02772807663691556, stderr: 0.00015112607613118435}
  M_R_fit: {value: 212.32052782180878, stderr: 0.6049307343521164}
  A_H_fit: 0.0001997448886825226
  A_H_paper_eq20: 0.0002496811108531533
  A_H_loop: 0.00022764965844585924
  A_H_loop_stderr: 6.5193957036330936e-06
  n_points: 16765
  r2: 0.9075526158006633
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 191.7377759373206
  fixed_M_R:
    B_L: {value: 0.016720941332967892, stderr: 0.00015684236800507317}
    B_U: {value: 0.027720733483310507, stderr: 0.0001573907306217943}
    M_R: 191.7377759373206
    A_H_fit: 0.0001999875366732528
    A_H_paper_eq20: 0.00024998442084156594
    n_points: 16765
    r2: 0.8997231349169139
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -4.19605e-05)"]
