run:
  steps: 60240800
  cycles: 1000
  wall_time_s: 1573.520230597
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.2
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
  first_cycle: 122
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 31.761574005738154, stderr: 5.767483357742425e-05}
  zeta: {value: 0.2116291667358626, stderr: 6.163308491564216e-07}
  M_R_kPa: {value: 304.91111045508626, stderr: 0.0005536784023432728}
permanent:
  strain_rate: {value: 1.7186706121216246e-09, stderr: 3.640032520282589e-11}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 1.1818296515992452, stderr: 0.5543195026529489}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.71867e-09 +- 3.64003e-11 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.0424678039791, stderr: 1.8804358208052482e-05}
  B_U: {value: 0.06170617362180114, stderr: 1.8802871339228404e-05}
  M_R_fit: {value: 32.208974324681044, stderr: 0.0011783308872151377}
  A_H_fit: 0.00013889863680120154
  A_H_paper_eq20: 0.00017362329600150196
  A_H_loop: 0.00013936907049944035
  A_H_loop_stderr: 1.3026708289621286e-09
  n_points: 88779
  r2: 0.9998837093877023
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 122, last_cycle: 1000, cycles: 879}
  M_R_eq14: 31.761400176454476
  fixed_M_R:
    B_L: {value: 0.042463106241512484, stderr: 3.073387402184193e-05}
    B_U: {value: 0.061696493547399735, stderr: 3.073142289632344e-05}
    M_R: 31.761400176454476
    A_H_fit: 0.0001388794663852163
    A_H_paper_eq20: 0.0001735993329815204
    n_points: 88779
    r2: 0.9996893528924123
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0006073329169062216
  sigma1_error_max: 0.010971765426683877
  sigma1_rms_error_max: 0.0043337189423366205
energy:
  A_H_loop: {value: 0.00013943670383319534, stderr: 1.324265248614296e-09}
  dissipated_energy_steady: 7.140946052380912e-05
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
