run:
  steps: 60123000
  cycles: 1000
  wall_time_s: 5175.720088899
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
  solid_fraction_start: 0.8801546965752027
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 214
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 31.513423242585457, stderr: 0.0014123576205160048}
  zeta: {value: 0.21744975027527078, stderr: 1.5549579385345276e-05}
  M_R_kPa: {value: 302.5288631288204, stderr: 0.013558633156953647}
permanent:
  strain_rate: {value: 1.8534426152339372e-07, stderr: 6.54512231104129e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.460337514810634, stderr: 0.05976001270513813}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: decaying
  note: "the strain rate is still falling (rate ~ N^-alpha, decay exponent 0.460338 +- 0.05976 over cycles 341-1000 (tolerance 0.2)): post-compaction is not over, the rate 1.85344e-07 per cycle over cycles 668-1000 is not a steady rate; run more cycles"
hysteresis:
  B_L: {value: 0.037237033768313985, stderr: 1.1595107977846646e-05}
  B_U: {value: 0.04967391534626844, stderr: 1.1593380048222555e-05}
  M_R_fit: {value: 31.75749139974914, stderr: 0.0007062123494907523}
  A_H_fit: 0.00011588126548610991
  A_H_paper_eq20: 0.0001448515818576374
  A_H_loop: 0.0001158230910640595
  A_H_loop_stderr: 3.156973343691672e-08
  n_points: 79487
  r2: 0.9999612580904143
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 214, last_cycle: 1000, cycles: 787}
  M_R_eq14: 31.513267761203043
  fixed_M_R:
    B_L: {value: 0.037233878231664276, stderr: 1.843582795026013e-05}
    B_U: {value: 0.049669100233582356, stderr: 1.8433073130743074e-05}
    M_R: 31.513267761203043
    A_H_fit: 0.0001158706379536622
    A_H_paper_eq20: 0.00014483829744207775
    n_points: 79487
    r2: 0.9999020594698913
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0007548968225444619
  sigma1_error_max: 0.03597337881072926
  sigma1_rms_error_max: 0.007497082062256821
energy:
  A_H_loop: {value: 0.00011591042345493763, stderr: 3.1682185233026435e-08}
  dissipated_energy_steady: 5.886460956472626e-05
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 8.26396e-05, wall stress errors 0.00139473, 0.00167766, unbalanced force 0.00197905), then at friction 0.1: equilibrium: E_kin/E_el = 6.17048e-05, wall stress errors 0.00136783, 0.00125157, unbalanced force 0.0019182"
  - "cyclic: cycles done"
warnings: []
