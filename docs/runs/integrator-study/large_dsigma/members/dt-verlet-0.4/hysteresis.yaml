source: "/work/runs/integrator-study/large_dsigma/members/dt-verlet-0.4"
hysteresis:
  B_L: {value: 0.016563554788361228, stderr: 0.00011827846417901138}
  B_U: {value: 0.02693933495062827, stderr: 0.00011829791171011487}
  M_R_fit: {value: 212.61390410411596, stderr: 0.47731390039442645}
  A_H_fit: 0.0001957630038254527
  A_H_paper_eq20: 0.0002447037547818159
  A_H_loop: 0.00022158993547837985
  A_H_loop_stderr: 4.297051539621105e-06
  n_points: 16079
  r2: 0.94244304840201
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 21, last_cycle: 100, cycles: 80}
  M_R_eq14: 192.26012711428658
  fixed_M_R:
    B_L: {value: 0.016606298713597825, stderr: 0.0001261865456643498}
    B_U: {value: 0.02693606439217165, stderr: 0.00012621097793555496}
    M_R: 192.26012711428658
    A_H_fit: 0.0001959406339759626
    A_H_paper_eq20: 0.00024492579246995327
    n_points: 16079
    r2: 0.9344813326823108
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.70781e-05)"]
