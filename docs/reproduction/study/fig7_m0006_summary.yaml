run:
  steps: 18155800
  cycles: 300
  wall_time_s: 1225.633780909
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
  solid_fraction_start: 0.8776243557239501
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 56
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 32.515460025985725, stderr: 0.0027262449081812577}
  zeta: {value: 0.20259074758346446, stderr: 3.502548517473142e-05}
  M_R_kPa: {value: 312.14841624946297, stderr: 0.026171951118540072}
permanent:
  strain_rate: {value: 1.5027645502840784e-07, stderr: 1.871702499091598e-09}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: -0.4154155995511811, stderr: 0.6428682610120883}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: undetermined
  note: strain rate 1.50276e-07 +- 1.8717e-09 per cycle, but whether it is steady is not resolved (decay exponent -0.415416 +- 0.642868 over cycles 101-300 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.03586308632916205, stderr: 3.597807904093614e-05}
  B_U: {value: 0.052186998364515624, stderr: 3.597191306498438e-05}
  M_R_fit: {value: 32.98837359885151, stderr: 0.002364794220539294}
  A_H_fit: 0.00011740011292490358
  A_H_paper_eq20: 0.00014675014115612947
  A_H_loop: 0.00011810394878188841
  A_H_loop_stderr: 5.609085764346798e-08
  n_points: 24745
  r2: 0.9998749012893563
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 56, last_cycle: 300, cycles: 245}
  M_R_eq14: 32.513079113034095
  fixed_M_R:
    B_L: {value: 0.0358586830879504, stderr: 5.890597111656136e-05}
    B_U: {value: 0.05217837434341745, stderr: 5.8895845630696344e-05}
    M_R: 32.513079113034095
    A_H_fit: 0.00011738274324182381
    A_H_paper_eq20: 0.00014672842905227978
    n_points: 24745
    r2: 0.9996646384720661
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0007169470679997351
  sigma1_error_max: 0.054311791406134846
  sigma1_rms_error_max: 0.005133224672452731
energy:
  A_H_loop: {value: 0.00011819347149371915, stderr: 5.599234281545246e-08}
  dissipated_energy_steady: 5.983561674794554e-05
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 6.49117e-05, wall stress errors 0.000920562, 0.00145354, unbalanced force 0.00197159), then at friction 0.1: equilibrium: E_kin/E_el = 5.66797e-05, wall stress errors 0.000592394, 0.00111213, unbalanced force 0.00183643"
  - "cyclic: cycles done"
warnings: []
