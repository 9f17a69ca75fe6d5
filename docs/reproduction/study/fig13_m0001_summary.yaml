run:
  steps: 6160200
  cycles: 100
  wall_time_s: 646.856090917
  particles: 400
  scene: fig13
  program: ratchet 0.1.0
loading:
  P0: 1.2
  stress_unit: kPa
  P0_over_kn: 6e-04
  P0_2d: 1200
  dsigma: 0.02
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.8420630261387684
steady:
  first_cycle: 2
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 142.72041110282694, stderr: 0.03298065424214513}
  zeta: {value: 0.12106909382233184, stderr: 0.00015206645868337862}
  M_R_kPa: {value: 171.26449332339232, stderr: 0.039576785090574156}
permanent:
  strain_rate: {value: 2.3329786067652057e-09, stderr: 2.7279081944895562e-09}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 5.99999999999995, stderr: 9.48405980014976}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: shakedown
  note: strain rate 2.33298e-09 +- 2.72791e-09 per cycle over cycles 68-100 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.01882344492710055, stderr: 0.00010128621330681238}
  B_U: {value: 0.023573672711158445, stderr: 0.00010128588113819651}
  M_R_fit: {value: 143.74596209547462, stderr: 0.012571002746833121}
  A_H_fit: 5.652949018434533e-08
  A_H_paper_eq20: 7.066186273043167e-08
  A_H_loop: 5.702117437423425e-08
  A_H_loop_stderr: 3.047474885567022e-10
  n_points: 9998
  r2: 0.9999236104087761
  residual_space: linear
  dsigma: 0.02
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 2, last_cycle: 100, cycles: 99}
  M_R_eq14: 142.74749203365994
  fixed_M_R:
    B_L: {value: 0.018820195201435092, stderr: 0.00012970441724579238}
    B_U: {value: 0.02356617997925582, stderr: 0.00012970394683739747}
    M_R: 142.74749203365994
    A_H_fit: 5.651516690758788e-08
    A_H_paper_eq20: 7.064395863448485e-08
    n_points: 9998
    r2: 0.9998747186084191
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.002738452814266542
  sigma1_error_max: 0.00142328662748481
  sigma1_rms_error_max: 0.0003707727263099001
energy:
  A_H_loop: {value: 5.698425211259316e-08, stderr: 2.2263243890785482e-10}
  dissipated_energy_steady: 3.887956165069855e-08
stages:
  - "compression: equilibrium: E_kin/E_el = 2.59099e-05, wall stress errors 0.000350873, 0.000779336, unbalanced force 0.00199179"
  - "cyclic: cycles done"
warnings: []
