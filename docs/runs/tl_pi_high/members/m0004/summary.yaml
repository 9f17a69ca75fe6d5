run:
  steps: 60240800
  cycles: 1000
  wall_time_s: 1488.45895764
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
  solid_fraction_start: 0.8756558685617561
preparation:
  friction: 2
  trials: 2
steady:
  first_cycle: 134
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 29.9070056321102, stderr: 6.386768552950537e-05}
  zeta: {value: 0.2866839701492142, stderr: 1.1818533229801683e-06}
  M_R_kPa: {value: 287.1072540682579, stderr: 0.0006131297810832516}
permanent:
  strain_rate: {value: -8.484326651299375e-11, stderr: 4.387233962451686e-12}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 5.99999999999995, stderr: 6.822955239387269}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate -8.48433e-11 +- 4.38723e-12 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.04862363617270567, stderr: 2.055023193609738e-05}
  B_U: {value: 0.06177020056423103, stderr: 2.0545184960579317e-05}
  M_R_fit: {value: 30.454178354763442, stderr: 0.0017270352426661528}
  A_H_fit: 0.0004967722653162151
  A_H_paper_eq20: 0.0006209653316452689
  A_H_loop: 0.0004960044069846596
  A_H_loop_stderr: 2.080845701608178e-09
  n_points: 87567
  r2: 0.9997313660689424
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 134, last_cycle: 1000, cycles: 867}
  M_R_eq14: 29.888662162040376
  fixed_M_R:
    B_L: {value: 0.04861532060517483, stderr: 3.097060889033997e-05}
    B_U: {value: 0.06175755617450171, stderr: 3.096297284681937e-05}
    M_R: 29.888662162040376
    A_H_fit: 0.0004966779455085445
    A_H_paper_eq20: 0.0006208474318856804
    n_points: 87567
    r2: 0.9993898557851348
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0004161345452099777
  sigma1_error_max: 0.04861362371849287
  sigma1_rms_error_max: 0.006611622567372523
energy:
  A_H_loop: {value: 0.0004962882915133433, stderr: 1.1941762537218025e-09}
  dissipated_energy_steady: 0.00024305567078100065
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
