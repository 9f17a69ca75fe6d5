run:
  steps: 60093400
  cycles: 1000
  wall_time_s: 1265.839277685
  particles: 400
  scene: fig10
  program: ratchet 0.1.0
loading:
  P0: 1.6
  stress_unit: kPa
  P0_over_kn: 0.001
  P0_2d: 1600
  dsigma: 0.1
  period_ts: 3000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 1600000
  thickness: 1
  solid_fraction_start: 0.8427829436261344
preparation:
  friction: 0.01
  trials: 0
steady:
  first_cycle: 3
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 118.4562442990951, stderr: 0.0025066856126841363}
  zeta: {value: 0.10779132080913732, stderr: 1.4661797444103e-05}
  M_R_kPa: {value: 189.52999087855218, stderr: 0.004010696980294618}
permanent:
  strain_rate: {value: 1.9311941650842228e-09, stderr: 2.034240112784911e-10}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.39373844782885214, stderr: 6.662714030462466}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: shakedown
  note: strain rate 1.93119e-09 +- 2.03424e-10 per cycle over cycles 668-1000 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.012629384990220647, stderr: 7.051634322790971e-06}
  B_U: {value: 0.017519941056671942, stderr: 7.051049701046593e-06}
  M_R_fit: {value: 119.5988620765436, stderr: 0.0030383195365180976}
  A_H_fit: 5.024887674482099e-06
  A_H_paper_eq20: 6.281109593102624e-06
  A_H_loop: 5.09703816854314e-06
  A_H_loop_stderr: 4.5450158195438055e-10
  n_points: 100798
  r2: 0.9999353571007276
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 3, last_cycle: 1000, cycles: 998}
  M_R_eq14: 118.45908333304008
  fixed_M_R:
    B_L: {value: 0.012627956819704356, stderr: 1.0976863818812129e-05}
    B_U: {value: 0.017516817498717568, stderr: 1.0975947834062821e-05}
    M_R: 118.45908333304008
    A_H_fit: 5.024129053070322e-06
    A_H_paper_eq20: 6.280161316337902e-06
    n_points: 100798
    r2: 0.9998433601545049
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0011631692604715694
  sigma1_error_max: 0.006297828318575949
  sigma1_rms_error_max: 0.001982596844932063
energy:
  A_H_loop: {value: 5.100848297555686e-06, stderr: 4.3136374911846597e-10}
  dissipated_energy_steady: 2.704654380237479e-06
stages:
  - "compression: prepared at friction 0.01 (equilibrium: E_kin/E_el = 9.83437e-05, wall stress errors 0.00152449, 0.00103698, unbalanced force 0.00180295), then at friction 0.1: equilibrium: E_kin/E_el = 3.68799e-05, wall stress errors 0.000568684, 0.00060265, unbalanced force 0.00194978"
  - "cyclic: cycles done"
warnings: []
