run:
  steps: 4263800
  cycles: 100
  wall_time_s: 51.381890951
  particles: 400
  scene: integrator-large-dsigma/dt-verlet-0.1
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
  M_R: {value: 201.25387877159568, stderr: 1.4941787627965915}
  zeta: {value: 0.5927855008308978, stderr: 0.003489901713964282}
  M_R_kPa: {value: 40.250775754319136, stderr: 0.2988357525593183}
permanent:
  strain_rate: {value: 0.00015248476721622543, stderr: 5.735039833524511e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: -0.1876390999136089, stderr: 0.5004815939483029}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000152485 +- 5.73504e-06 per cycle, but whether it is steady is not resolved (decay exponent -0.187639 +- 0.500482 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.01646540581619076, stderr: 0.00012597136998862275}
  B_U: {value: 0.026677850226336407, stderr: 0.0001261099285409788}
  M_R_fit: {value: 213.5504085814533, stderr: 0.5132572084268683}
  A_H_fit: 0.00019414465219137221
  A_H_paper_eq20: 0.0002426808152392153
  A_H_loop: 0.00021969700363662728
  A_H_loop_stderr: 5.591619228715545e-06
  n_points: 16682
  r2: 0.9320993381865761
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.24596636369313
  fixed_M_R:
    B_L: {value: 0.016511539212278672, stderr: 0.0001329841553147386}
    B_U: {value: 0.026678332626762162, stderr: 0.00013313509846363426}
    M_R: 193.24596636369313
    A_H_fit: 0.00019435442327568373
    A_H_paper_eq20: 0.00024294302909460465
    n_points: 16682
    r2: 0.924319042742139
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.70892e-05)", "cycle 5 left out: it recovers no strain on unloading (gamma_R = -0.000131873)"]
checks:
  energy_balance_error_max: 0.00017901634485375576
  sigma1_error_max: 0.21111771106783128
  sigma1_rms_error_max: 0.01860290776581967
energy:
  A_H_loop: {value: 0.00021972703394997311, stderr: 5.607075167229242e-06}
  dissipated_energy_steady: 0.00013814310302066838
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
