run:
  steps: 93400
  cycles: 0
  wall_time_s: 6.279343218
  particles: 400
  scene: fig10-preparation
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 0.001
  P0_2d: 1600
  dsigma: 0
  period_ts: 0
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: ~
  solid_fraction_start_reason: no cyclic stage ran
preparation:
  friction: 0.01
  trials: 2
steady:
  first_cycle: 0
  last_cycle: 0
  found: false
resilient:
  M_R: {value: ~, stderr: ~, reason: no cyclic stage ran}
  zeta: {value: ~, stderr: ~, reason: no cyclic stage ran}
  M_R_kPa: {value: ~, stderr: ~, reason: no cyclic stage ran}
permanent:
  strain_rate: {value: ~, stderr: ~, reason: no cyclic stage ran}
  rate_window: {first_cycle: 0, last_cycle: 0}
  decay_exponent: {value: ~, stderr: ~, reason: no cyclic stage ran}
  trend_window: {first_cycle: 0, last_cycle: 0}
  regime: undetermined
  note: ""
hysteresis: {}
checks:
  energy_balance_error_max: 0
  sigma1_error_max: 0
  sigma1_rms_error_max: 0
energy:
  A_H_loop: {value: ~, stderr: ~, reason: no cyclic stage ran}
  dissipated_energy_steady: 0
stages:
  - "compression: target solid fraction 0.93 +- 0.005: 0.842783 at preparation friction 0.01 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.829265 to 0.842783 with preparation friction in [0.01, 2]); prepared at friction 0.01 (equilibrium: E_kin/E_el = 9.83437e-05, wall stress errors 0.00152449, 0.00103698, unbalanced force 0.00180295), then at friction 0.1: equilibrium: E_kin/E_el = 3.68799e-05, wall stress errors 0.000568684, 0.00060265, unbalanced force 0.00194978"
warnings:
  - "stage compression: target solid fraction 0.93 +- 0.005: 0.842783 at preparation friction 0.01 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.829265 to 0.842783 with preparation friction in [0.01, 2]); prepared at friction 0.01 (equilibrium: E_kin/E_el = 9.83437e-05, wall stress errors 0.00152449, 0.00103698, unbalanced force 0.00180295), then at friction 0.1: equilibrium: E_kin/E_el = 3.68799e-05, wall stress errors 0.000568684, 0.00060265, unbalanced force 0.00194978"
