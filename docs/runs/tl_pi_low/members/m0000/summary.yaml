run:
  steps: 60240800
  cycles: 1000
  wall_time_s: 1353.683461503
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.05
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8756558685617561
preparation:
  friction: 2
  trials: 2
steady:
  first_cycle: 25
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 39.84469617049499, stderr: 0.00024177322002354122}
  zeta: {value: 0.08059921050665372, stderr: 3.949772278211916e-06}
  M_R_kPa: {value: 382.5090832367519, stderr: 0.0023210229122259955}
permanent:
  strain_rate: {value: 1.0650095665231904e-10, stderr: 8.936949069953465e-11}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 5.99999999999995, stderr: 16.648994404718664}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.06501e-10 +- 8.93695e-11 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.016243060054957948, stderr: 1.1629475296539809e-05}
  B_U: {value: 0.024728951164480265, stderr: 1.162954086231458e-05}
  M_R_fit: {value: 39.98231355255479, stderr: 0.00028084815648865335}
  A_H_fit: 8.535835670716296e-07
  A_H_paper_eq20: 1.066979458839537e-06
  A_H_loop: 8.563633243892383e-07
  A_H_loop_stderr: 1.2678517159261966e-10
  n_points: 98576
  r2: 0.9999951373456365
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 25, last_cycle: 1000, cycles: 976}
  M_R_eq14: 39.84500061959143
  fixed_M_R:
    B_L: {value: 0.016242638642129312, stderr: 2.1574993461112858e-05}
    B_U: {value: 0.024727520247308746, stderr: 2.157511447902297e-05}
    M_R: 39.84500061959143
    A_H_fit: 8.53544976863293e-07
    A_H_paper_eq20: 1.066931221079116e-06
    n_points: 98576
    r2: 0.9999832637207415
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.004909507941332018
  sigma1_error_max: 0.01095752798600036
  sigma1_rms_error_max: 0.004755396019256991
energy:
  A_H_loop: {value: 8.568335793392867e-07, stderr: 1.2647069645585835e-10}
  dissipated_energy_steady: 4.903004997451313e-07
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.875656 at preparation friction 2 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.875656 to 0.882568 with preparation friction in [0.1, 2]); prepared at friction 2 (equilibrium: E_kin/E_el = 6.06639e-05, wall stress errors 0.000417348, 0.000941957, unbalanced force 0.0019888), then at friction 0.1: equilibrium: E_kin/E_el = 7.51249e-05, wall stress errors 0.00110872, 0.00128545, unbalanced force 0.00199877"
