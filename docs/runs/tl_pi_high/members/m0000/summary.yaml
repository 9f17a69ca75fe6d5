run:
  steps: 60240800
  cycles: 1000
  wall_time_s: 1151.886166832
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
  solid_fraction_start: 0.8756558685617561
preparation:
  friction: 2
  trials: 2
steady:
  first_cycle: 59
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 36.03153741732031, stderr: 0.0001773122434987545}
  zeta: {value: 0.14130432294238443, stderr: 2.407078130288674e-06}
  M_R_kPa: {value: 345.90275920627494, stderr: 0.0017021975375880432}
permanent:
  strain_rate: {value: 9.979608873790356e-10, stderr: 1.3237048810652324e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 4.206483017039364, stderr: 6.3418867534639025}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 9.97961e-10 +- 1.3237e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.030548173877332035, stderr: 9.183407376857538e-06}
  B_U: {value: 0.04332344757732114, stderr: 9.182975153413233e-06}
  M_R_fit: {value: 36.352897738138736, stderr: 0.0005499506617659673}
  A_H_fit: 4.1552787068242406e-05
  A_H_paper_eq20: 5.194098383530301e-05
  A_H_loop: 4.167552470997056e-05
  A_H_loop_stderr: 2.356095656400426e-09
  n_points: 95142
  r2: 0.9999783944832539
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 59, last_cycle: 1000, cycles: 942}
  M_R_eq14: 36.03065555503733
  fixed_M_R:
    B_L: {value: 0.03054663334423757, stderr: 1.9853064915308556e-05}
    B_U: {value: 0.043319582199870026, stderr: 1.9852126284204355e-05}
    M_R: 36.03065555503733
    A_H_fit: 4.1549746243560515e-05
    A_H_paper_eq20: 5.193718280445064e-05
    n_points: 95142
    r2: 0.9998990243441117
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0010527036138529156
  sigma1_error_max: 0.01096700075886381
  sigma1_rms_error_max: 0.004471885281961324
energy:
  A_H_loop: {value: 4.17051034357783e-05, stderr: 2.3814818524488145e-09}
  dissipated_energy_steady: 2.1528852283451917e-05
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
