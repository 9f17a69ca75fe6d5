source: "/work/runs/integrator-study/large_dsigma/members/t0-x8"
hysteresis:
  B_L: {value: 0.009707083657339922, stderr: 3.2088033428576844e-05}
  B_U: {value: 0.0144211689343877, stderr: 3.208233901879622e-05}
  M_R_fit: {value: 267.32740759279864, stderr: 0.20968358373389454}
  A_H_fit: 0.00010857713666277429
  A_H_paper_eq20: 0.00013572142082846788
  A_H_loop: 0.00011007874789711192
  A_H_loop_stderr: 8.459961839056637e-07
  n_points: 11859
  r2: 0.9938271120176057
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 42, last_cycle: 100, cycles: 59}
  M_R_eq14: 257.4957706674202
  fixed_M_R:
    B_L: {value: 0.009706619635147231, stderr: 3.514718253238553e-05}
    B_U: {value: 0.014420516907040134, stderr: 3.51409437276733e-05}
    M_R: 257.4957706674202
    A_H_fit: 0.00010857211443984314
    A_H_paper_eq20: 0.00013571514304980392
    n_points: 11859
    r2: 0.9925933828839132
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
