run:
  steps: 13597100
  cycles: 100
  wall_time_s: 170.71960529199998
  particles: 400
  scene: integrator-large-dsigma/dt-gear5-0.2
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
  M_R: {value: 201.4188337246829, stderr: 1.6062011048724365}
  zeta: {value: 0.5986712849832986, stderr: 0.007449626868314303}
  M_R_kPa: {value: 40.283766744936585, stderr: 0.32124022097448734}
permanent:
  strain_rate: {value: 0.0001578985904967833, stderr: 4.675317837390293e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -0.30256850229727705, stderr: 0.4924077648405565}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000157899 +- 4.67532e-06 per cycle, but whether it is steady is not resolved (decay exponent -0.302569 +- 0.492408 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.016471880629316624, stderr: 0.00012342838501836858}
  B_U: {value: 0.026118457913796845, stderr: 0.00012347137423937056}
  M_R_fit: {value: 215.79708505232273, stderr: 0.5113074576519726}
  A_H_fit: 0.00019165652344401058
  A_H_paper_eq20: 0.0002395706543050132
  A_H_loop: 0.00021722400753561768
  A_H_loop_stderr: 5.479044005238418e-06
  n_points: 16766
  r2: 0.9337387263583949
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.61388523025133
  fixed_M_R:
    B_L: {value: 0.016516389037768704, stderr: 0.0001317485161717254}
    B_U: {value: 0.02609288806508411, stderr: 0.00013179685928320242}
    M_R: 193.61388523025133
    A_H_fit: 0.00019174174696283763
    A_H_paper_eq20: 0.00023967718370354705
    n_points: 16766
    r2: 0.9244957825948326
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -5.5894e-05)", "cycle 5 left out: it recovers no strain on unloading (gamma_R = -0.00033298)"]
checks:
  energy_balance_error_max: 5.344795053409792e-05
  sigma1_error_max: 0.20568206017674417
  sigma1_rms_error_max: 0.019137333880825017
energy:
  A_H_loop: {value: 0.00021726931820430784, stderr: 5.478904660171202e-06}
  dissipated_energy_steady: 0.0001358741331472987
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
