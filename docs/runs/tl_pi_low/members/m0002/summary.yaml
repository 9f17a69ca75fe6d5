run:
  steps: 60240800
  cycles: 1000
  wall_time_s: 956.3716532929999
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.1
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
  first_cycle: 32
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 38.29195987926616, stderr: 0.00014495064429281086}
  zeta: {value: 0.10695812745348485, stderr: 2.392208536747692e-06}
  M_R_kPa: {value: 367.6028148409551, stderr: 0.0013915261852109843}
permanent:
  strain_rate: {value: 1.3445627155475968e-10, stderr: 1.001618549100636e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 5.99999999999995, stderr: 7.380239267226909}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.34456e-10 +- 1.00162e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.02691558409278896, stderr: 1.2387600208355285e-05}
  B_U: {value: 0.03684987265785471, stderr: 1.2387440176994604e-05}
  M_R_fit: {value: 38.50686537424353, stderr: 0.000554963412228553}
  A_H_fit: 1.062757612510728e-05
  A_H_paper_eq20: 1.3284470156384099e-05
  A_H_loop: 1.0580167112867634e-05
  A_H_loop_stderr: 2.4223006004743416e-10
  n_points: 97869
  r2: 0.9999797300667951
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 32, last_cycle: 1000, cycles: 969}
  M_R_eq14: 38.29099512779835
  fixed_M_R:
    B_L: {value: 0.026914493711955527, stderr: 1.9833744507197193e-05}
    B_U: {value: 0.03684762989483314, stderr: 1.983348665927165e-05}
    M_R: 38.29099512779835
    A_H_fit: 1.0627020601131444e-05
    A_H_paper_eq20: 1.3283775751414306e-05
    n_points: 97869
    r2: 0.9999480372837679
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0017701448828056283
  sigma1_error_max: 0.010962256031211037
  sigma1_rms_error_max: 0.004541210497328201
energy:
  A_H_loop: {value: 1.0587441539461747e-05, stderr: 2.4163057568040015e-10}
  dissipated_energy_steady: 5.514511844298787e-06
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
