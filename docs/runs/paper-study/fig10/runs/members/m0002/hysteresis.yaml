source: "/work/runs/paper-study/fig10/runs/members/m0002"
hysteresis:
  B_L: {value: 0.012629384990220647, stderr: 7.051634322790971e-06}
  B_U: {value: 0.017519941056671942, stderr: 7.051049701046593e-06}
  M_R_fit: {value: 119.5988620765436, stderr: 0.0030383195365180976}
  A_H_fit: 5.024887674482099e-06
  A_H_paper_eq20: 6.281109593102624e-06
  A_H_loop: 5.09703816854314e-06
  A_H_loop_stderr: 4.5450158195438055e-10
  n_points: 100798
  r2: 0.9999353571007276
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 3, last_cycle: 1000, cycles: 998}
  M_R_eq14: 118.45908333304008
  fixed_M_R:
    B_L: {value: 0.012627956819704356, stderr: 1.0976863818812129e-05}
    B_U: {value: 0.017516817498717568, stderr: 1.0975947834062821e-05}
    M_R: 118.45908333304008
    A_H_fit: 5.024129053070322e-06
    A_H_paper_eq20: 6.280161316337902e-06
    n_points: 100798
    r2: 0.9998433601545049
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
