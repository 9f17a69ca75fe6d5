run:
  steps: 60114400
  cycles: 1000
  wall_time_s: 3522.477497726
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
  solid_fraction_start: 0.8765645200662843
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 431
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 29.6648563165003, stderr: 0.00978787468556001}
  zeta: {value: 0.2759503536925227, stderr: 0.00020355129634861798}
  M_R_kPa: {value: 284.7826206384029, stderr: 0.09396359698137609}
permanent:
  strain_rate: {value: 2.4450474308899023e-07, stderr: 2.0303193843055336e-09}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.31731367743030503, stderr: 2.469541499533146}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 2.44505e-07 +- 2.03032e-09 per cycle, but whether it is steady is not resolved (decay exponent 0.317314 +- 2.46954 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.040594087870003716, stderr: 2.503725318620635e-05}
  B_U: {value: 0.052948867425667547, stderr: 2.5033315364254654e-05}
  M_R_fit: {value: 30.10302690980244, stderr: 0.002055633050474129}
  A_H_fit: 0.00042094329883052067
  A_H_paper_eq20: 0.0005261791235381507
  A_H_loop: 0.00042186115215175874
  A_H_loop_stderr: 6.067057450053143e-07
  n_points: 57570
  r2: 0.9997404117564056
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 431, last_cycle: 1000, cycles: 570}
  M_R_eq14: 29.662281158094274
  fixed_M_R:
    B_L: {value: 0.04058813702934387, stderr: 3.37997466356761e-05}
    B_U: {value: 0.05293957541280754, stderr: 3.379440165210785e-05}
    M_R: 29.662281158094274
    A_H_fit: 0.0004208747059896813
    A_H_paper_eq20: 0.0005260933824871016
    n_points: 57570
    r2: 0.9995269069047564
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00048485785459705875
  sigma1_error_max: 0.021457441485408957
  sigma1_rms_error_max: 0.005572726407589282
energy:
  A_H_loop: {value: 0.00042215186989362274, stderr: 6.124131898502472e-07}
  dissipated_energy_steady: 0.0002127113755326999
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.22818e-05, wall stress errors 0.00109977, 0.00107958, unbalanced force 0.00197127), then at friction 0.1: equilibrium: E_kin/E_el = 6.7278e-05, wall stress errors 0.00100686, 0.00107186, unbalanced force 0.00193568"
  - "cyclic: cycles done"
warnings: []
