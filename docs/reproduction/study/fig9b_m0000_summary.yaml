run:
  steps: 60114400
  cycles: 1000
  wall_time_s: 4636.866212701
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.05
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8765645200662843
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 4
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 37.828015698110235, stderr: 0.00021575074588047242}
  zeta: {value: 0.09738732592450496, stderr: 1.743861081439801e-05}
  M_R_kPa: {value: 363.14895070185827, stderr: 0.002071207160452535}
permanent:
  strain_rate: {value: 1.3092822030669118e-09, stderr: 6.359846700191989e-11}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.408606809613834, stderr: 2.8458755640963322}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.30928e-09 +- 6.35985e-11 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.013745513126471296, stderr: 6.4131846970014354e-06}
  B_U: {value: 0.023386396941892023, stderr: 6.413196407030064e-06}
  M_R_fit: {value: 37.883459365439904, stderr: 0.00013901998599963848}
  A_H_fit: 7.735814597575693e-07
  A_H_paper_eq20: 9.669768246969616e-07
  A_H_loop: 7.668128105930558e-07
  A_H_loop_stderr: 2.9624347589999883e-11
  n_points: 100697
  r2: 0.9999986441889223
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 4, last_cycle: 1000, cycles: 997}
  M_R_eq14: 37.82792271614281
  fixed_M_R:
    B_L: {value: 0.0137453814732016, stderr: 1.0320105967342858e-05}
    B_U: {value: 0.02338577116225537, stderr: 1.0320124517832437e-05}
    M_R: 37.82792271614281
    A_H_fit: 7.735656799053536e-07
    A_H_paper_eq20: 9.66957099881692e-07
    n_points: 100697
    r2: 0.999996489052703
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.005757054047047472
  sigma1_error_max: 0.012893155187145178
  sigma1_rms_error_max: 0.006010965461728456
energy:
  A_H_loop: {value: 7.672630042090646e-07, stderr: 3.100837949277772e-11}
  dissipated_energy_steady: 4.33384093249056e-07
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.22818e-05, wall stress errors 0.00109977, 0.00107958, unbalanced force 0.00197127), then at friction 0.1: equilibrium: E_kin/E_el = 6.7278e-05, wall stress errors 0.00100686, 0.00107186, unbalanced force 0.00193568"
  - "cyclic: cycles done"
warnings: []
