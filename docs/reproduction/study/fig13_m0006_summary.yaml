run:
  steps: 6164200
  cycles: 100
  wall_time_s: 580.175889852
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8410329460230416
steady:
  first_cycle: 17
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 135.2058890116101, stderr: 0.15123703828231944}
  zeta: {value: 0.2013575501408368, stderr: 0.0005233460130427698}
  M_R_kPa: {value: 162.24706681393212, stderr: 0.18148444593878332}
permanent:
  strain_rate: {value: 3.4756432613604108e-06, stderr: 1.0501385789991775e-07}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 0.1566353264089968, stderr: 0.9605183460732712}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 3.47564e-06 +- 1.05014e-07 per cycle, but whether it is steady is not resolved (decay exponent 0.156635 +- 0.960518 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.014151021663286523, stderr: 3.380507132534098e-05}
  B_U: {value: 0.018591742340907165, stderr: 3.378919778320943e-05}
  M_R_fit: {value: 138.75086888592236, stderr: 0.039143119203299166}
  A_H_fit: 4.365701867225825e-05
  A_H_paper_eq20: 5.457127334032282e-05
  A_H_loop: 4.403892543604789e-05
  A_H_loop_stderr: 1.2905377507554702e-07
  n_points: 8484
  r2: 0.999351031695688
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 17, last_cycle: 100, cycles: 84}
  M_R_eq14: 135.17425993924923
  fixed_M_R:
    B_L: {value: 0.014144849193603844, stderr: 4.824738383280576e-05}
    B_U: {value: 0.018581638483729016, stderr: 4.8224575031127265e-05}
    M_R: 135.17425993924923
    A_H_fit: 4.363531690311049e-05
    A_H_paper_eq20: 5.454414612888811e-05
    n_points: 8484
    r2: 0.9986779126121695
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.00044787280347348104
  sigma1_error_max: 0.0027537774317417663
  sigma1_rms_error_max: 0.000619130968383989
energy:
  A_H_loop: {value: 4.406359258247014e-05, stderr: 1.2894991645211798e-07}
  dissipated_energy_steady: 2.3994439536799445e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 2.23699e-05, wall stress errors 0.000135627, 0.000143108, unbalanced force 0.00197335"
  - "cyclic: cycles done"
warnings: []
