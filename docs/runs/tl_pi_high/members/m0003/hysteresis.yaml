source: "/work/runs/tl_pi_high/members/m0003"
hysteresis:
  B_L: {value: 0.0332231099635135, stderr: 1.1479865166464845e-05}
  B_U: {value: 0.04135344232395306, stderr: 1.1479364564405175e-05}
  M_R_fit: {value: 34.10230142911615, stderr: 0.0008065415011666359}
  A_H_fit: 9.943540304995544e-05
  A_H_paper_eq20: 0.0001242942538124443
  A_H_loop: 9.98146013616798e-05
  A_H_loop_stderr: 3.793394665905834e-09
  n_points: 97970
  r2: 0.9999458630702313
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 31, last_cycle: 1000, cycles: 970}
  M_R_eq14: 33.78039507743644
  fixed_M_R:
    B_L: {value: 0.033220345034301706, stderr: 1.8712987934867455e-05}
    B_U: {value: 0.04134931148581894, stderr: 1.8712167798734173e-05}
    M_R: 33.78039507743644
    A_H_fit: 9.942620869349423e-05
    A_H_paper_eq20: 0.00012428276086686777
    n_points: 97970
    r2: 0.999856149653858
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
