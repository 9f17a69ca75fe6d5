run:
  steps: 18155800
  cycles: 300
  wall_time_s: 728.882527995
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
  solid_fraction_start: 0.8776243557239501
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 39
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 38.68128957500414, stderr: 0.00011033697441442448}
  zeta: {value: 0.08846250199549623, stderr: 2.3910065922851276e-06}
  M_R_kPa: {value: 371.34037992003977, stderr: 0.001059234954378475}
permanent:
  strain_rate: {value: 4.915251382579488e-09, stderr: 1.22879298187247e-10}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: -1.7093768844615864, stderr: 0.7425907958336507}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: shakedown
  note: strain rate 4.91525e-09 +- 1.22879e-10 per cycle over cycles 201-300 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.04097046948261239, stderr: 4.5722710586401915e-05}
  B_U: {value: 0.05171171861335918, stderr: 4.57229780444775e-05}
  M_R_fit: {value: 38.84125984895824, stderr: 0.0010421523300865943}
  A_H_fit: 1.9308789186660745e-06
  A_H_paper_eq20: 2.4135986483325932e-06
  A_H_loop: 1.921676556120316e-06
  A_H_loop_stderr: 8.412125614212461e-11
  n_points: 26462
  r2: 0.9999809796776531
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 39, last_cycle: 300, cycles: 262}
  M_R_eq14: 38.681811919119575
  fixed_M_R:
    B_L: {value: 0.04096876020884773, stderr: 6.289073805413212e-05}
    B_U: {value: 0.05170893274785047, stderr: 6.289110285392283e-05}
    M_R: 38.681811919119575
    A_H_fit: 1.930785269931213e-06
    A_H_paper_eq20: 2.413481587414016e-06
    n_points: 26462
    r2: 0.9999640131563267
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0023645488069094847
  sigma1_error_max: 0.03932447334481526
  sigma1_rms_error_max: 0.005489006155307861
energy:
  A_H_loop: {value: 1.9228393282238204e-06, stderr: 8.289012987780073e-11}
  dissipated_energy_steady: 1.0408665469554757e-06
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 6.49117e-05, wall stress errors 0.000920562, 0.00145354, unbalanced force 0.00197159), then at friction 0.1: equilibrium: E_kin/E_el = 5.66797e-05, wall stress errors 0.000592394, 0.00111213, unbalanced force 0.00183643"
  - "cyclic: cycles done"
warnings: []
