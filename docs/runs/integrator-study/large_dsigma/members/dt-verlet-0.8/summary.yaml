run:
  steps: 763800
  cycles: 100
  wall_time_s: 14.320044198
  particles: 400
  scene: integrator-large-dsigma/dt-verlet-0.8
  program: ratchet 0.1.0
loading:
  P0: 0.2
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 200
  dsigma: 0.3
  period_ts: 2000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.819523832010979
steady:
  first_cycle: 18
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 200.0749787054045, stderr: 1.729672483472606}
  zeta: {value: 0.596024863994171, stderr: 0.0038528359905307757}
  M_R_kPa: {value: 40.0149957410809, stderr: 0.34593449669452125}
permanent:
  strain_rate: {value: 0.00016759310369285813, stderr: 6.936871197307395e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -0.3165574822523872, stderr: 0.5486597545426456}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000167593 +- 6.93687e-06 per cycle, but whether it is steady is not resolved (decay exponent -0.316557 +- 0.54866 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.016706408576461634, stderr: 0.00013757255465022012}
  B_U: {value: 0.0265174630675071, stderr: 0.00013809140892997532}
  M_R_fit: {value: 214.64663184762415, stderr: 0.566754391989529}
  A_H_fit: 0.0001945074223978593
  A_H_paper_eq20: 0.00024313427799732413
  A_H_loop: 0.00021979827154028066
  A_H_loop_stderr: 6.272661524573686e-06
  n_points: 16683
  r2: 0.9197266803960367
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.6049039380605
  fixed_M_R:
    B_L: {value: 0.01673097310272657, stderr: 0.00014438497125221557}
    B_U: {value: 0.026507216587173907, stderr: 0.00014493064668194658}
    M_R: 193.6049039380605
    A_H_fit: 0.00019457185360455213
    A_H_paper_eq20: 0.00024321481700569019
    n_points: 16683
    r2: 0.911572813120826
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.85233e-05)", "cycle 2 left out: it recovers no strain on unloading (gamma_R = -0.000168143)", "cycle 5 left out: it recovers no strain on unloading (gamma_R = -9.40476e-05)"]
checks:
  energy_balance_error_max: 0.001412005434748511
  sigma1_error_max: 0.18201765067525333
  sigma1_rms_error_max: 0.020651099364647832
energy:
  A_H_loop: {value: 0.00021999776372909566, stderr: 6.373796267670003e-06}
  dissipated_energy_steady: 0.00013925697477778896
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
