run:
  steps: 60114400
  cycles: 1000
  wall_time_s: 3553.253623498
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
  solid_fraction_start: 0.8765645200662843
preparation:
  friction: 0.1
  trials: 0
steady:
  first_cycle: 124
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 33.75420296118487, stderr: 0.0008851098814636071}
  zeta: {value: 0.18914371279544923, stderr: 8.419570214744697e-06}
  M_R_kPa: {value: 324.0403484273748, stderr: 0.008497054862050627}
permanent:
  strain_rate: {value: 1.6076853699428657e-07, stderr: 1.3490505733287116e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.08207205589659593, stderr: 0.06035990471019096}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 1.60769e-07 +- 1.34905e-10 per cycle, but whether it is steady is not resolved (decay exponent 0.0820721 +- 0.0603599 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.03338737878396331, stderr: 9.659592256012216e-06}
  B_U: {value: 0.04702996391550232, stderr: 9.658261618973887e-06}
  M_R_fit: {value: 34.044605840628236, stderr: 0.0006763327971418886}
  A_H_fit: 0.00010722312359928753
  A_H_paper_eq20: 0.00013402890449910944
  A_H_loop: 0.00010721464711128183
  A_H_loop_stderr: 8.144747519695652e-09
  n_points: 88577
  r2: 0.9999655399357436
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 124, last_cycle: 1000, cycles: 877}
  M_R_eq14: 33.757614269020834
  fixed_M_R:
    B_L: {value: 0.03338472596466101, stderr: 1.691822728504026e-05}
    B_U: {value: 0.0470252516667644, stderr: 1.691588923964689e-05}
    M_R: 33.757614269020834
    A_H_fit: 0.00010721330350856723
    A_H_paper_eq20: 0.00013401662938570904
    n_points: 88577
    r2: 0.9998942906783703
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0007682730066059538
  sigma1_error_max: 0.015168913257923355
  sigma1_rms_error_max: 0.0060292501056056
energy:
  A_H_loop: {value: 0.00010729669467919795, stderr: 8.283879616002014e-09}
  dissipated_energy_steady: 5.456161655867221e-05
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.22818e-05, wall stress errors 0.00109977, 0.00107958, unbalanced force 0.00197127), then at friction 0.1: equilibrium: E_kin/E_el = 6.7278e-05, wall stress errors 0.00100686, 0.00107186, unbalanced force 0.00193568"
  - "cyclic: cycles done"
warnings: []
