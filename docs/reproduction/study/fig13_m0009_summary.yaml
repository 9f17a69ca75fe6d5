run:
  steps: 6160200
  cycles: 100
  wall_time_s: 529.672056211
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.3
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8420630261387684
steady:
  first_cycle: 17
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 86.29472687751202, stderr: 0.061097854898991624}
  zeta: {value: 0.4012705255438958, stderr: 0.00024420882596908907}
  M_R_kPa: {value: 103.55367225301443, stderr: 0.07331742587878995}
permanent:
  strain_rate: {value: 5.0979271820293985e-06, stderr: 1.4010104123819782e-07}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -1.9021582428024444, stderr: 0.6905148120206237}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: collapse
  note: the strain rate grows (rate ~ N^-alpha, decay exponent -1.90216 +- 0.690515 over cycles 35-100 (tolerance 0.2))
hysteresis:
  B_L: {value: 0.016231869497298598, stderr: 3.850882492595743e-05}
  B_U: {value: 0.026586589535043968, stderr: 3.844954966466377e-05}
  M_R_fit: {value: 88.95300546543336, stderr: 0.027367491133342685}
  A_H_fit: 0.00019268306564554152
  A_H_paper_eq20: 0.00024085383205692688
  A_H_loop: 0.00019476036224037353
  A_H_loop_stderr: 3.0197444162282254e-07
  n_points: 8484
  r2: 0.999246174141119
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 17, last_cycle: 100, cycles: 84}
  M_R_eq14: 86.19209826505575
  fixed_M_R:
    B_L: {value: 0.016219925355475614, stderr: 5.811943713756407e-05}
    B_U: {value: 0.02656105380113276, stderr: 5.802905281562784e-05}
    M_R: 86.19209826505575
    A_H_fit: 0.00019251440620473767
    A_H_paper_eq20: 0.00024064300775592212
    n_points: 8484
    r2: 0.9982826913529372
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00031815703777665454
  sigma1_error_max: 0.003357852245067683
  sigma1_rms_error_max: 0.0010706832975050195
energy:
  A_H_loop: {value: 0.00019489562236706202, stderr: 2.976198226776913e-07}
  dissipated_energy_steady: 9.841676998294597e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 2.59099e-05, wall stress errors 0.000350873, 0.000779336, unbalanced force 0.00199179"
  - "cyclic: cycles done"
warnings: []
