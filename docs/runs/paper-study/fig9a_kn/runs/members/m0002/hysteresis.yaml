source: "/work/runs/paper-study/fig9a_kn/runs/members/m0002"
hysteresis:
  B_L: {value: 0.007108677935300775, stderr: 5.315061843264516e-06}
  B_U: {value: 0.008708107736679776, stderr: 5.307443775911323e-06}
  M_R_fit: {value: 375.3749083939906, stderr: 0.044702507864792664}
  A_H_fit: 2.108904756264074e-05
  A_H_paper_eq20: 2.636130945330092e-05
  A_H_loop: 2.1353508262327296e-05
  A_H_loop_stderr: 5.3798527145978355e-09
  n_points: 87567
  r2: 0.9988417703461607
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 134, last_cycle: 1000, cycles: 867}
  M_R_eq14: 357.3900078292973
  fixed_M_R:
    B_L: {value: 0.007089498170887135, stderr: 9.265606653215473e-06}
    B_U: {value: 0.008682178442706657, stderr: 9.252045264390384e-06}
    M_R: 357.3900078292973
    A_H_fit: 2.1028902151458395e-05
    A_H_paper_eq20: 2.6286127689322995e-05
    n_points: 87567
    r2: 0.9964798401442025
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
