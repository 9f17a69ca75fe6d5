run:
  steps: 60170600
  cycles: 1000
  wall_time_s: 2053.274560418
  particles: 400
  scene: fig9a
  program: ratchet 0.1.0
loading:
  P0: 4.8
  stress_unit: kPa
  P0_over_kn: 0.003
  P0_2d: 4800
  dsigma: 0.2
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8609724505739248
steady:
  first_cycle: 18
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 53.65268132867974, stderr: 0.0011001641217570548}
  zeta: {value: 0.15472885639957085, stderr: 1.000838461819762e-05}
  M_R_kPa: {value: 257.53287037766273, stderr: 0.005280787784433863}
permanent:
  strain_rate: {value: 1.0197383024454928e-07, stderr: 5.677822357432473e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.1840247418713619, stderr: 0.35302640346977565}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 1.01974e-07 +- 5.67782e-10 per cycle, but whether it is steady is not resolved (decay exponent -0.184025 +- 0.353026 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.024988063315530246, stderr: 9.450298695109897e-06}
  B_U: {value: 0.03161353815113081, stderr: 9.449135762611347e-06}
  M_R_fit: {value: 54.46533566868303, stderr: 0.0016920801401131263}
  A_H_fit: 7.546880195554809e-05
  A_H_paper_eq20: 9.43360024444351e-05
  A_H_loop: 7.56979782684552e-05
  A_H_loop_stderr: 5.1112720057089624e-09
  n_points: 99283
  r2: 0.9999058820586164
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 1000, cycles: 983}
  M_R_eq14: 53.67165140798772
  fixed_M_R:
    B_L: {value: 0.024983967122538468, stderr: 1.71207090638885e-05}
    B_U: {value: 0.03160702059266361, stderr: 1.7118591352437553e-05}
    M_R: 53.67165140798772
    A_H_fit: 7.545465028693613e-05
    A_H_paper_eq20: 9.431831285867015e-05
    n_points: 99283
    r2: 0.9996910916999011
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0006879475950045255
  sigma1_error_max: 0.005188242193168824
  sigma1_rms_error_max: 0.0016915795297367058
energy:
  A_H_loop: {value: 7.57717820027679e-05, stderr: 4.5434279687208845e-09}
  dissipated_energy_steady: 3.879321044950165e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 1.81388e-05, wall stress errors 6.02713e-05, 4.91906e-05, unbalanced force 0.00199747"
  - "cyclic: cycles done"
warnings: []
