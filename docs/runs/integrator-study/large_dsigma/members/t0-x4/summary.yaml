run:
  steps: 16263800
  cycles: 100
  wall_time_s: 201.547322915
  particles: 400
  scene: integrator-large-dsigma/t0-x4
  program: ratchet 0.1.0
loading:
  P0: 0.2
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 200
  dsigma: 0.3
  period_ts: 8000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.819523832010979
steady:
  first_cycle: 42
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 260.659936297196, stderr: 0.5502303749641726}
  zeta: {value: 0.4829218767053924, stderr: 0.0006577289409162606}
  M_R_kPa: {value: 52.1319872594392, stderr: 0.11004607499283453}
permanent:
  strain_rate: {value: 3.526593818058334e-05, stderr: 4.936880729416195e-07}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 1.0009387997484231, stderr: 0.3333503750050401}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: decaying
  note: "the strain rate is still falling (rate ~ N^-alpha, decay exponent 1.00094 +- 0.33335 over cycles 35-100 (tolerance 0.2)): post-compaction is not over, the rate 3.52659e-05 per cycle over cycles 68-100 is not a steady rate; run more cycles"
hysteresis:
  B_L: {value: 0.009525315551523967, stderr: 2.6444287025655945e-05}
  B_U: {value: 0.013868936075076293, stderr: 2.643493792580802e-05}
  M_R_fit: {value: 271.96052326197383, stderr: 0.17859303162794993}
  A_H_fit: 0.00010527413231970114
  A_H_paper_eq20: 0.00013159266539962644
  A_H_loop: 0.00010696825541931489
  A_H_loop_stderr: 3.3520741027147816e-07
  n_points: 11859
  r2: 0.9956529911132138
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 42, last_cycle: 100, cycles: 59}
  M_R_eq14: 260.4542737694332
  fixed_M_R:
    B_L: {value: 0.009522474440758258, stderr: 3.10830484262875e-05}
    B_U: {value: 0.013865356149378854, stderr: 3.1072036008634466e-05}
    M_R: 260.4542737694332
    A_H_fit: 0.00010524523765561699
    A_H_paper_eq20: 0.00013155654706952123
    n_points: 11859
    r2: 0.9939936345837692
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -0.000459031)"]
checks:
  energy_balance_error_max: 6.722642643157993e-05
  sigma1_error_max: 0.02195512092765406
  sigma1_rms_error_max: 0.004226224301867258
energy:
  A_H_loop: {value: 0.0001069875752606117, stderr: 3.3520968811925597e-07}
  dissipated_energy_steady: 5.7091911168082465e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
