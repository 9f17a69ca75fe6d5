source: "/work/runs/paper-study/fig10/runs/members/m0003"
hysteresis:
  B_L: {value: 0.016023202742328234, stderr: 7.426148634055525e-06}
  B_U: {value: 0.02001043294513081, stderr: 7.425760961510873e-06}
  M_R_fit: {value: 131.6084761768576, stderr: 0.0038762680474814684}
  A_H_fit: 6.0056059479098415e-06
  A_H_paper_eq20: 7.507007434887302e-06
  A_H_loop: 6.033841321089833e-06
  A_H_loop_stderr: 6.394819577131961e-10
  n_points: 100697
  r2: 0.9999135741379116
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 4, last_cycle: 1000, cycles: 997}
  M_R_eq14: 129.6942605888849
  fixed_M_R:
    B_L: {value: 0.01602076924969819, stderr: 1.3880841419500875e-05}
    B_U: {value: 0.02000564928251482, stderr: 1.3880108286773822e-05}
    M_R: 129.6942605888849
    A_H_fit: 6.004403088702169e-06
    A_H_paper_eq20: 7.505503860877711e-06
    n_points: 100697
    r2: 0.9996980378356101
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
