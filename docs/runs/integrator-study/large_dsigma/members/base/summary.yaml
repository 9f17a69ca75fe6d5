run:
  steps: 4263800
  cycles: 100
  wall_time_s: 58.735726173
  particles: 400
  scene: integrator-large-dsigma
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
  M_R: {value: 196.4631306051378, stderr: 2.0424336335464095}
  zeta: {value: 0.6171968719881706, stderr: 0.013857185284189022}
  M_R_kPa: {value: 39.29262612102756, stderr: 0.40848672670928193}
permanent:
  strain_rate: {value: 0.00015791656555812244, stderr: 4.446246003039766e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -0.00420147456068427, stderr: 0.33698046886997873}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000157917 +- 4.44625e-06 per cycle, but whether it is steady is not resolved (decay exponent -0.00420147 +- 0.33698 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.017635260592059145, stderr: 0.00013954886436370298}
  B_U: {value: 0.027923917296009293, stderr: 0.00014018495421094478}
  M_R_fit: {value: 208.2858061200321, stderr: 0.5433575266642201}
  A_H_fit: 0.00020501630049630796
  A_H_paper_eq20: 0.0002562703756203849
  A_H_loop: 0.00023405209627521458
  A_H_loop_stderr: 6.130811472482124e-06
  n_points: 16682
  r2: 0.9218063895023759
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 188.0571805186237
  fixed_M_R:
    B_L: {value: 0.017704154122809797, stderr: 0.00014647398427632802}
    B_U: {value: 0.02795015171297133, stderr: 0.00014715067219567407}
    M_R: 188.0571805186237
    A_H_fit: 0.0002054443762610151
    A_H_paper_eq20: 0.0002568054703262688
    n_points: 16682
    r2: 0.9138355852111959
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.71239e-05)", "cycle 2 left out: it recovers no strain on unloading (gamma_R = -0.00048744)"]
checks:
  energy_balance_error_max: 0.00018601770763029395
  sigma1_error_max: 0.18487812502235035
  sigma1_rms_error_max: 0.017894426877425644
energy:
  A_H_loop: {value: 0.00023408102019166876, stderr: 6.118428180431871e-06}
  dissipated_energy_steady: 0.0001472401383048004
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
