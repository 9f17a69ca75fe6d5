run:
  steps: 6164200
  cycles: 100
  wall_time_s: 605.085846112
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.3
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8410329460230416
steady:
  first_cycle: 12
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 116.49743993377528, stderr: 0.27627222795251716}
  zeta: {value: 0.2944900621122917, stderr: 0.001081470276277879}
  M_R_kPa: {value: 139.79692792053032, stderr: 0.33152667354302057}
permanent:
  strain_rate: {value: 5.161875727538004e-06, stderr: 1.0076643398691612e-07}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 1.8626652274996744, stderr: 0.10984708845682475}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: decaying
  note: "the strain rate is still falling (rate ~ N^-alpha, decay exponent 1.86267 +- 0.109847 over cycles 35-100 (tolerance 0.2)): post-compaction is not over, the rate 5.16188e-06 per cycle over cycles 68-100 is not a steady rate; run more cycles"
hysteresis:
  B_L: {value: 0.016207115668884622, stderr: 4.437150924906178e-05}
  B_U: {value: 0.0200093790081372, stderr: 4.436122614449787e-05}
  M_R_fit: {value: 120.3589362623802, stderr: 0.05800054712837134}
  A_H_fit: 0.0001629742260465982
  A_H_paper_eq20: 0.00020371778255824774
  A_H_loop: 0.00016440588081216814
  A_H_loop_stderr: 1.2348537761318695e-06
  n_points: 8989
  r2: 0.9980740244105352
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 12, last_cycle: 100, cycles: 89}
  M_R_eq14: 116.4036210193518
  fixed_M_R:
    B_L: {value: 0.016196735311660992, stderr: 5.5297355692766496e-05}
    B_U: {value: 0.01999395518407361, stderr: 5.5284172700094894e-05}
    M_R: 116.4036210193518
    A_H_fit: 0.0001628581072308057
    A_H_paper_eq20: 0.0002035726340385071
    n_points: 8989
    r2: 0.9970083952628344
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00031248333589156685
  sigma1_error_max: 0.011481986223458529
  sigma1_rms_error_max: 0.0029342487117711216
energy:
  A_H_loop: {value: 0.0001644389269153009, stderr: 1.2391785341876104e-06}
  dissipated_energy_steady: 8.552847426329729e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 2.23699e-05, wall stress errors 0.000135627, 0.000143108, unbalanced force 0.00197335"
  - "cyclic: cycles done"
warnings: []
