source: "/work/runs/integrator-study/large_dsigma/members/dt-verlet-0.8"
hysteresis:
  B_L: {value: 0.016706408576461634, stderr: 0.00013757255465022012}
  B_U: {value: 0.0265174630675071, stderr: 0.00013809140892997532}
  M_R_fit: {value: 214.64663184762415, stderr: 0.566754391989529}
  A_H_fit: 0.0001945074223978593
  A_H_paper_eq20: 0.00024313427799732413
  A_H_loop: 0.00021979827154028066
  A_H_loop_stderr: 6.272661524573686e-06
  n_points: 16683
  r2: 0.9197266803960367
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.6049039380605
  fixed_M_R:
    B_L: {value: 0.01673097310272657, stderr: 0.00014438497125221557}
    B_U: {value: 0.026507216587173907, stderr: 0.00014493064668194658}
    M_R: 193.6049039380605
    A_H_fit: 0.00019457185360455213
    A_H_paper_eq20: 0.00024321481700569019
    n_points: 16683
    r2: 0.911572813120826
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.85233e-05)", "cycle 2 left out: it recovers no strain on unloading (gamma_R = -0.000168143)", "cycle 5 left out: it recovers no strain on unloading (gamma_R = -9.40476e-05)"]
