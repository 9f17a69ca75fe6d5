source: "/work/runs/paper-study/fig9a_kn/runs/members/m0001"
hysteresis:
  B_L: {value: 0.018063767296663917, stderr: 7.8765382152601e-06}
  B_U: {value: 0.02220635970987743, stderr: 7.874218784454786e-06}
  M_R_fit: {value: 102.24042321586329, stderr: 0.004959958776463276}
  A_H_fit: 5.3693502675388465e-05
  A_H_paper_eq20: 6.711687834423559e-05
  A_H_loop: 5.407696522067029e-05
  A_H_loop_stderr: 6.199764737803587e-09
  n_points: 97364
  r2: 0.9997780391091791
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 37, last_cycle: 1000, cycles: 964}
  M_R_eq14: 99.89582107611548
  fixed_M_R:
    B_L: {value: 0.018057791237902014, stderr: 1.4532224604846617e-05}
    B_U: {value: 0.022197293599086045, stderr: 1.4527921976324291e-05}
    M_R: 99.89582107611548
    A_H_fit: 5.367344644931742e-05
    A_H_paper_eq20: 6.709180806164677e-05
    n_points: 97364
    r2: 0.9992444287540307
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
