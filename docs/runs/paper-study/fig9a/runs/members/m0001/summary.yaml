run:
  steps: 74511600
  cycles: 1000
  wall_time_s: 1160.649237782
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 0.16
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 160
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8183167432982773
steady:
  first_cycle: 11
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 282.7285018876386, stderr: 0.9299052814817662}
  zeta: {value: 0.405184472018404, stderr: 0.0014961557612777573}
  M_R_kPa: {value: 45.23656030202217, stderr: 0.14878484503708259}
permanent:
  strain_rate: {value: 2.2366382933039648e-06, stderr: 4.010778235056495e-08}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 2.659073575150635, stderr: 0.5643912964479859}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: decaying
  note: "the strain rate is still falling (rate ~ N^-alpha, decay exponent 2.65907 +- 0.564391 over cycles 341-1000 (tolerance 0.2)): post-compaction is not over, the rate 2.23664e-06 per cycle over cycles 668-1000 is not a steady rate; run more cycles"
hysteresis:
  B_L: {value: 0.009813026197480678, stderr: 6.667169898937135e-05}
  B_U: {value: 0.017317702962195643, stderr: 6.662835684309564e-05}
  M_R_fit: {value: 289.5610074943292, stderr: 0.33234342608145634}
  A_H_fit: 3.61743055462351e-05
  A_H_paper_eq20: 4.521788193279387e-05
  A_H_loop: 3.784980821445507e-05
  A_H_loop_stderr: 8.142461434909456e-07
  n_points: 99989
  r2: 0.8943458257063114
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 11, last_cycle: 1000, cycles: 990}
  M_R_eq14: 276.82920272212243
  fixed_M_R:
    B_L: {value: 0.009799728217734546, stderr: 6.72037440425447e-05}
    B_U: {value: 0.01729473528978476, stderr: 6.715840288304589e-05}
    M_R: 276.82920272212243
    A_H_fit: 3.6125951343359075e-05
    A_H_paper_eq20: 4.515743917919885e-05
    n_points: 99989
    r2: 0.8926491080288981
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00034325163539677175
  sigma1_error_max: 0.07580003686452419
  sigma1_rms_error_max: 0.006604792575907905
energy:
  A_H_loop: {value: 3.786973243719127e-05, stderr: 8.140800341324732e-07}
  dissipated_energy_steady: 2.5973723903286822e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 9.97114e-05, wall stress errors 6.6327e-06, 1.45625e-05, unbalanced force 0.000107878"
  - "cyclic: cycles done"
warnings: []
