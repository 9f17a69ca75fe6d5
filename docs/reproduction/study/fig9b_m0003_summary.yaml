run:
  steps: 60123000
  cycles: 1000
  wall_time_s: 6667.426268282999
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
  solid_fraction_start: 0.8801546965752027
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 26
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 36.49578100481933, stderr: 0.00028702774035213683}
  zeta: {value: 0.1172385238554738, stderr: 7.3312744707483065e-06}
  M_R_kPa: {value: 350.35949764626554, stderr: 0.0027554663073805137}
permanent:
  strain_rate: {value: 2.6223814823924685e-08, stderr: 2.1983370362545034e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.1468177775060437, stderr: 0.38727759586417615}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 2.62238e-08 +- 2.19834e-10 per cycle, but whether it is steady is not resolved (decay exponent 0.146818 +- 0.387278 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.016196145206085394, stderr: 6.005103783031486e-06}
  B_U: {value: 0.026775205095913593, stderr: 6.004957763199016e-06}
  M_R_fit: {value: 36.64654862929394, stderr: 0.00024357647961020747}
  A_H_fit: 7.161891716999832e-06
  A_H_paper_eq20: 8.952364646249792e-06
  A_H_loop: 7.23259922917801e-06
  A_H_loop_stderr: 6.00695049725508e-10
  n_points: 98475
  r2: 0.9999956548599559
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 26, last_cycle: 1000, cycles: 975}
  M_R_eq14: 36.49560468129906
  fixed_M_R:
    B_L: {value: 0.01619576546848643, stderr: 1.333636910751539e-05}
    B_U: {value: 0.026773584524752522, stderr: 1.3336043635625531e-05}
    M_R: 36.49560468129906
    A_H_fit: 7.161558332206495e-06
    A_H_paper_eq20: 8.951947915258117e-06
    n_points: 98475
    r2: 0.9999785690031787
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0025423580280854326
  sigma1_error_max: 0.012442515148216593
  sigma1_rms_error_max: 0.004932002829499579
energy:
  A_H_loop: {value: 7.237837962297162e-06, stderr: 5.924274794823273e-10}
  dissipated_energy_steady: 4.013147828427175e-06
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 8.26396e-05, wall stress errors 0.00139473, 0.00167766, unbalanced force 0.00197905), then at friction 0.1: equilibrium: E_kin/E_el = 6.17048e-05, wall stress errors 0.00136783, 0.00125157, unbalanced force 0.0019182"
  - "cyclic: cycles done"
warnings: []
