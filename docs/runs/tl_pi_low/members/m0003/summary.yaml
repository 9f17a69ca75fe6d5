run:
  steps: 60105800
  cycles: 1000
  wall_time_s: 967.934380298
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.1
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8769273233692924
preparation:
  friction: 0.1
  trials: 2
steady:
  first_cycle: 6
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 38.02854963473487, stderr: 0.00040359002518641833}
  zeta: {value: 0.10241764188393866, stderr: 8.422928499846623e-06}
  M_R_kPa: {value: 365.07407649345475, stderr: 0.003874464241789616}
permanent:
  strain_rate: {value: 8.988162381723824e-11, stderr: 2.928353037641313e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 5.99999999999995, stderr: 21.00713831184634}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 8.98816e-11 +- 2.92835e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.021915792161041184, stderr: 7.6095303516600075e-06}
  B_U: {value: 0.028395696259048402, stderr: 7.609423827797422e-06}
  M_R_fit: {value: 38.120265165850434, stderr: 0.000334062545799849}
  A_H_fit: 8.385248070014932e-06
  A_H_paper_eq20: 1.0481560087518665e-05
  A_H_loop: 8.470946751524155e-06
  A_H_loop_stderr: 6.972356448774156e-10
  n_points: 100495
  r2: 0.999992295220942
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 6, last_cycle: 1000, cycles: 995}
  M_R_eq14: 38.02822864186987
  fixed_M_R:
    B_L: {value: 0.021915490212560285, stderr: 1.0092220060875144e-05}
    B_U: {value: 0.02839500415930613, stderr: 1.0092078339351752e-05}
    M_R: 38.02822864186987
    A_H_fit: 8.38508239531107e-06
    A_H_paper_eq20: 1.0481352994138838e-05
    n_points: 100495
    r2: 0.999986447411989
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.002162214272721519
  sigma1_error_max: 0.009473214614471814
  sigma1_rms_error_max: 0.0033052488420583516
energy:
  A_H_loop: {value: 8.477315288875081e-06, stderr: 6.883425432747232e-10}
  dissipated_energy_steady: 4.578467084798143e-06
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
