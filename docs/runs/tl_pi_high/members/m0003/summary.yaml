run:
  steps: 60105800
  cycles: 1000
  wall_time_s: 1616.903825333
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
  solid_fraction_start: 0.8769273233692924
preparation:
  friction: 0.1
  trials: 2
steady:
  first_cycle: 31
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 33.780197014231085, stderr: 0.0002429169862119148}
  zeta: {value: 0.17328604966746397, stderr: 5.6470781865064266e-06}
  M_R_kPa: {value: 324.2898913366184, stderr: 0.002332003067634382}
permanent:
  strain_rate: {value: 1.8863809999147174e-09, stderr: 4.909708247730694e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.5329023532452464, stderr: 3.014687578571314}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.88638e-09 +- 4.90971e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.0332231099635135, stderr: 1.1479865166464845e-05}
  B_U: {value: 0.04135344232395306, stderr: 1.1479364564405175e-05}
  M_R_fit: {value: 34.10230142911615, stderr: 0.0008065415011666359}
  A_H_fit: 9.943540304995544e-05
  A_H_paper_eq20: 0.0001242942538124443
  A_H_loop: 9.98146013616798e-05
  A_H_loop_stderr: 3.793394665905834e-09
  n_points: 97970
  r2: 0.9999458630702313
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 31, last_cycle: 1000, cycles: 970}
  M_R_eq14: 33.78039507743644
  fixed_M_R:
    B_L: {value: 0.033220345034301706, stderr: 1.8712987934867455e-05}
    B_U: {value: 0.04134931148581894, stderr: 1.8712167798734173e-05}
    M_R: 33.78039507743644
    A_H_fit: 9.942620869349423e-05
    A_H_paper_eq20: 0.00012428276086686777
    n_points: 97970
    r2: 0.999856149653858
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0008217926202191987
  sigma1_error_max: 0.009473131528408674
  sigma1_rms_error_max: 0.003528817730565471
energy:
  A_H_loop: {value: 9.9872986369354e-05, stderr: 3.795663533302242e-09}
  dissipated_energy_steady: 5.105523742871771e-05
stages:
  - "compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
  - "cyclic: cycles done"
warnings:
  - "stage compression: target solid fraction 0.85 +- 0.005: 0.876927 at preparation friction 0.1 after 2 trials (warning: not within tolerance; the trials reached solid fractions from 0.876927 to 0.881875 with preparation friction in [0.1, 2]); prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.89991e-05, wall stress errors 0.000933234, 0.00121297, unbalanced force 0.00189297), then at friction 0.1: equilibrium: E_kin/E_el = 6.81815e-05, wall stress errors 0.000490464, 0.00121029, unbalanced force 0.00187292"
