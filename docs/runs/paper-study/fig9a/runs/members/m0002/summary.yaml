run:
  steps: 60403200
  cycles: 1000
  wall_time_s: 893.5701487570001
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 0.4799999999999999
  stress_unit: kPa
  P0_over_kn: 3e-04
  P0_2d: 479.99999999999994
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.823696951717948
steady:
  first_cycle: 157
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 176.75681373782552, stderr: 0.03119167691006731}
  zeta: {value: 0.28571567775588924, stderr: 8.908768341858788e-05}
  M_R_kPa: {value: 84.84327059415624, stderr: 0.014972004916832307}
permanent:
  strain_rate: {value: 9.830502221690832e-09, stderr: 4.870695169735224e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.7261513989687707, stderr: 0.8342770434338209}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 9.8305e-09 +- 4.8707e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.013517328914518489, stderr: 1.0710628940481043e-05}
  B_U: {value: 0.016963449279407475, stderr: 1.0698712475616126e-05}
  M_R_fit: {value: 183.67116945784602, stderr: 0.021653670604363986}
  A_H_fit: 4.06410375919013e-05
  A_H_paper_eq20: 5.080129698987662e-05
  A_H_loop: 4.111208143196449e-05
  A_H_loop_stderr: 3.660950386370596e-08
  n_points: 85244
  r2: 0.9988834698258153
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 157, last_cycle: 1000, cycles: 844}
  M_R_eq14: 176.57531165884794
  fixed_M_R:
    B_L: {value: 0.013505527845915717, stderr: 1.646451911555744e-05}
    B_U: {value: 0.01694458373309641, stderr: 1.644606682406441e-05}
    M_R: 176.57531165884794
    A_H_fit: 4.0600148772016175e-05
    A_H_paper_eq20: 5.075018596502022e-05
    n_points: 85244
    r2: 0.9973615537545356
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0003510571272601991
  sigma1_error_max: 0.0067045310199961294
  sigma1_rms_error_max: 0.002246739352564753
energy:
  A_H_loop: {value: 4.114281606773288e-05, stderr: 3.65442217151875e-08}
  dissipated_energy_steady: 2.0788347760172176e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 9.97782e-05, wall stress errors 2.63861e-06, 4.37261e-05, unbalanced force 0.00121081"
  - "cyclic: cycles done"
warnings: []
