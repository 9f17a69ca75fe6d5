run:
  steps: 60105800
  cycles: 1000
  wall_time_s: 1380.2978371450001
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
  solid_fraction_start: 0.8769273233692924
preparation:
  friction: 0.1
  trials: 2
steady:
  first_cycle: 5
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 39.44993512888583, stderr: 0.00039683232623194636}
  zeta: {value: 0.08090898425093715, stderr: 8.698909905281433e-06}
  M_R_kPa: {value: 378.719377237304, stderr: 0.003809590331826685}
permanent:
  strain_rate: {value: 5.896926808810751e-12, stderr: 1.3745406162416326e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 5.99999999999995, stderr: 23.310957931997827}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 5.89693e-12 +- 1.37454e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.028589353560690246, stderr: 1.1942008359157332e-05}
  B_U: {value: 0.03631450456202317, stderr: 1.1941743225314978e-05}
  M_R_fit: {value: 39.46539262078625, stderr: 0.0002809762537718721}
  A_H_fit: 1.3521637108898632e-06
  A_H_paper_eq20: 1.6902046386123288e-06
  A_H_loop: 1.3456772471193895e-06
  A_H_loop_stderr: 4.8122460071443973e-11
  n_points: 100596
  r2: 0.999994904480224
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 5, last_cycle: 1000, cycles: 996}
  M_R_eq14: 39.44958131710216
  fixed_M_R:
    B_L: {value: 0.02858923761498801, stderr: 1.2128604312845368e-05}
    B_U: {value: 0.036314285797110574, stderr: 1.212833457484491e-05}
    M_R: 39.44958131710216
    A_H_fit: 1.352156737752054e-06
    A_H_paper_eq20: 1.6901959221900674e-06
    n_points: 100596
    r2: 0.9999947439470046
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0032337502750967853
  sigma1_error_max: 0.009473256156314114
  sigma1_rms_error_max: 0.0031060439014530287
energy:
  A_H_loop: {value: 1.34704157242488e-06, stderr: 4.4335573545584456e-11}
  dissipated_energy_steady: 7.508196812660109e-07
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
