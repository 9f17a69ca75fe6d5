run:
  steps: 60067000
  cycles: 1000
  wall_time_s: 1255.3448847280001
  particles: 400
  scene: fig10
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 0.001
  P0_2d: 1600
  dsigma: 0.1
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8451453703845938
preparation:
  friction: 0.01
  trials: 0
steady:
  first_cycle: 4
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 129.697638442405, stderr: 0.0045141885803029295}
  zeta: {value: 0.07226200918090778, stderr: 1.8349505619655357e-05}
  M_R_kPa: {value: 207.51622150784803, stderr: 0.007222701728484687}
permanent:
  strain_rate: {value: 3.3684278929163196e-09, stderr: 2.82243157638331e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.9381690280400365, stderr: 6.910647598020192}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 3.36843e-09 +- 2.82243e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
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
checks:
  energy_balance_error_max: 0.0009429839537202613
  sigma1_error_max: 0.012546510312794634
  sigma1_rms_error_max: 0.004452565649383024
energy:
  A_H_loop: {value: 6.037902767214647e-06, stderr: 6.355186578677831e-10}
  dissipated_energy_steady: 3.151922763506591e-06
stages:
  - "compression: prepared at friction 0.01 (equilibrium: E_kin/E_el = 7.9446e-05, wall stress errors 0.0009957, 0.000815159, unbalanced force 0.00178231), then at friction 0.1: equilibrium: E_kin/E_el = 8.95186e-05, wall stress errors 0.00118529, 0.0011374, unbalanced force 0.00181817"
  - "cyclic: cycles done"
warnings: []
