run:
  steps: 60149200
  cycles: 1000
  wall_time_s: 1968.637503506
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
  solid_fraction_start: 0.8583407178676606
steady:
  first_cycle: 15
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 49.85253331778926, stderr: 0.001652945190642516}
  zeta: {value: 0.1853523996815565, stderr: 2.030890507286056e-05}
  M_R_kPa: {value: 239.29215992538843, stderr: 0.007934136915084076}
permanent:
  strain_rate: {value: 6.624603161048832e-08, stderr: 1.204550773404212e-09}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: 0.6077839959988851, stderr: 0.7312425556097027}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: undetermined
  note: strain rate 6.6246e-08 +- 1.20455e-09 per cycle, but whether it is steady is not resolved (decay exponent 0.607784 +- 0.731243 over cycles 341-1000 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.020340282068409096, stderr: 7.40108145121017e-06}
  B_U: {value: 0.032301608894547446, stderr: 7.399657911893038e-06}
  M_R_fit: {value: 50.22062306234543, stderr: 0.0011261761770428788}
  A_H_fit: 7.018918795060872e-05
  A_H_paper_eq20: 8.773648493826092e-05
  A_H_loop: 7.035306910961812e-05
  A_H_loop_stderr: 7.635361533631974e-09
  n_points: 99586
  r2: 0.9999506022534306
  residual_space: linear
  dsigma: 0.2
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 15, last_cycle: 1000, cycles: 986}
  M_R_eq14: 49.86524694323534
  fixed_M_R:
    B_L: {value: 0.02033859988152895, stderr: 1.0503886961059147e-05}
    B_U: {value: 0.03229838152465015, stderr: 1.0501859417838263e-05}
    M_R: 49.86524694323534
    A_H_fit: 7.018264187490547e-05
    A_H_paper_eq20: 8.772830234363186e-05
    n_points: 99586
    r2: 0.9999005003777043
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0007775530082803193
  sigma1_error_max: 0.001963025679196151
  sigma1_rms_error_max: 0.0005364469242525601
energy:
  A_H_loop: {value: 7.039014238379597e-05, stderr: 7.378030005240081e-09}
  dissipated_energy_steady: 3.626790888531824e-05
stages:
  - "compression: equilibrium: E_kin/E_el = 1.08371e-05, wall stress errors 2.42692e-05, 0.000325862, unbalanced force 0.00199437"
  - "cyclic: cycles done"
warnings: []
