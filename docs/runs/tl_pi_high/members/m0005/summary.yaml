run:
  steps: 60105800
  cycles: 1000
  wall_time_s: 1481.762784477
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
  solid_fraction_start: 0.8769273233692924
preparation:
  friction: 0.1
  trials: 2
steady:
  first_cycle: 84
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 28.3278804880035, stderr: 0.00035209868926214515}
  zeta: {value: 0.2942580025989874, stderr: 7.784802598137419e-06}
  M_R_kPa: {value: 271.9476526848336, stderr: 0.0033801474169165933}
permanent:
  strain_rate: {value: 1.819816238412392e-09, stderr: 3.3980760561067014e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 5.99999999999995, stderr: 15.814488740850578}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.81982e-09 +- 3.39808e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.04390562131852823, stderr: 1.3749159600632667e-05}
  B_U: {value: 0.05995169496919241, stderr: 1.3747640018442546e-05}
  M_R_fit: {value: 28.77572960509479, stderr: 0.0010312456509724997}
  A_H_fit: 0.00046735792329474275
  A_H_paper_eq20: 0.0005841974041184286
  A_H_loop: 0.00046980697115893053
  A_H_loop_stderr: 8.483873256228938e-09
  n_points: 92617
  r2: 0.9998854552733397
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 84, last_cycle: 1000, cycles: 917}
  M_R_eq14: 28.326324730223178
  fixed_M_R:
    B_L: {value: 0.043898200704657706, stderr: 2.4270728464401708e-05}
    B_U: {value: 0.059940122875532104, stderr: 2.4268020185767607e-05}
    M_R: 28.326324730223178
    A_H_fit: 0.0004672724561108541
    A_H_paper_eq20: 0.0005840905701385675
    n_points: 92617
    r2: 0.9996430612064884
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0004526057222839404
  sigma1_error_max: 0.009473048440935772
  sigma1_rms_error_max: 0.0035006668681558206
energy:
  A_H_loop: {value: 0.0004701429619382167, stderr: 8.495728727968257e-09}
  dissipated_energy_steady: 0.00023269091381287758
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
