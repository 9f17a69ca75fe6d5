run:
  steps: 60105800
  cycles: 1000
  wall_time_s: 1174.1810890069999
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.15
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
  first_cycle: 17
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 35.940122266377124, stderr: 0.0011276908504784882}
  zeta: {value: 0.1350390132042558, stderr: 1.919003401310961e-05}
  M_R_kPa: {value: 345.0251737572204, stderr: 0.010825832164593487}
permanent:
  strain_rate: {value: 4.2325068760192025e-09, stderr: 4.753307369420133e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 3.239161709728112, stderr: 2.5365012281862165}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 4.23251e-09 +- 4.75331e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.02700624680014785, stderr: 8.480563004179794e-06}
  B_U: {value: 0.03372829528398257, stderr: 8.48036795942871e-06}
  M_R_fit: {value: 36.11252893052171, stderr: 0.0005011553214247132}
  A_H_fit: 3.4163179922323356e-05
  A_H_paper_eq20: 4.27039749029042e-05
  A_H_loop: 3.4359206519647237e-05
  A_H_loop_stderr: 1.817200218669614e-08
  n_points: 99384
  r2: 0.9999809563602433
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 17, last_cycle: 1000, cycles: 984}
  M_R_eq14: 35.94285178528123
  fixed_M_R:
    B_L: {value: 0.027005434996021538, stderr: 1.2476357165800505e-05}
    B_U: {value: 0.033726878234847026, stderr: 1.2476069210420564e-05}
    M_R: 35.94285178528123
    A_H_fit: 3.416192619236356e-05
    A_H_paper_eq20: 4.270240774045445e-05
    n_points: 99384
    r2: 0.9999587826002952
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0012755588245562694
  sigma1_error_max: 0.009473173071974816
  sigma1_rms_error_max: 0.0034585066565057335
energy:
  A_H_loop: {value: 3.4382120832145664e-05, stderr: 1.818348370638636e-08}
  dissipated_energy_steady: 1.8038746954818913e-05
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
