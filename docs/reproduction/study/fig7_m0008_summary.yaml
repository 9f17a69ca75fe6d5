run:
  steps: 18155800
  cycles: 300
  wall_time_s: 744.161361709
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.3
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8776243557239501
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 96
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 28.719181577140596, stderr: 0.011188327051501449}
  zeta: {value: 0.281326603864834, stderr: 0.00018045713220397793}
  M_R_kPa: {value: 275.7041431405497, stderr: 0.10740793969441391}
permanent:
  strain_rate: {value: 8.62747018612595e-06, stderr: 2.7411296947517985e-07}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 0.16207945617284453, stderr: 0.9366635978456543}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: undetermined
  note: strain rate 8.62747e-06 +- 2.74113e-07 per cycle, but whether it is steady is not resolved (decay exponent 0.162079 +- 0.936664 over cycles 101-300 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.046966671433292084, stderr: 4.5170743439850395e-05}
  B_U: {value: 0.06609260117008678, stderr: 4.515504077183477e-05}
  M_R_fit: {value: 29.227121288231118, stderr: 0.003495858738840019}
  A_H_fit: 0.0005087667267152048
  A_H_paper_eq20: 0.0006359584083940061
  A_H_loop: 0.0005095531058222319
  A_H_loop_stderr: 5.507673119108997e-07
  n_points: 20705
  r2: 0.9997171421987187
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 96, last_cycle: 300, cycles: 205}
  M_R_eq14: 28.71330822231732
  fixed_M_R:
    B_L: {value: 0.04695939937604452, stderr: 6.516295355683478e-05}
    B_U: {value: 0.0660801186025784, stderr: 6.514022752982918e-05}
    M_R: 28.71330822231732
    A_H_fit: 0.000508677830903803
    A_H_paper_eq20: 0.0006358472886297538
    n_points: 20705
    r2: 0.9994113235168799
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0004074936118576745
  sigma1_error_max: 0.04244873223550494
  sigma1_rms_error_max: 0.004535376339411033
energy:
  A_H_loop: {value: 0.0005098865410010759, stderr: 5.510356740506839e-07}
  dissipated_energy_steady: 0.00026149491104838574
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 6.49117e-05, wall stress errors 0.000920562, 0.00145354, unbalanced force 0.00197159), then at friction 0.1: equilibrium: E_kin/E_el = 5.66797e-05, wall stress errors 0.000592394, 0.00111213, unbalanced force 0.00183643"
  - "cyclic: cycles done"
warnings: []
