source: "/work/runs/tl_pi_low/members/m0000"
hysteresis:
  B_L: {value: 0.016243060054957948, stderr: 1.1629475296539809e-05}
  B_U: {value: 0.024728951164480265, stderr: 1.162954086231458e-05}
  M_R_fit: {value: 39.98231355255479, stderr: 0.00028084815648865335}
  A_H_fit: 8.535835670716296e-07
  A_H_paper_eq20: 1.066979458839537e-06
  A_H_loop: 8.563633243892383e-07
  A_H_loop_stderr: 1.2678517159261966e-10
  n_points: 98576
  r2: 0.9999951373456365
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 25, last_cycle: 1000, cycles: 976}
  M_R_eq14: 39.84500061959143
  fixed_M_R:
    B_L: {value: 0.016242638642129312, stderr: 2.1574993461112858e-05}
    B_U: {value: 0.024727520247308746, stderr: 2.157511447902297e-05}
    M_R: 39.84500061959143
    A_H_fit: 8.53544976863293e-07
    A_H_paper_eq20: 1.066931221079116e-06
    n_points: 98576
    r2: 0.9999832637207415
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
