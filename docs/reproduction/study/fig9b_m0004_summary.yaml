run:
  steps: 60114400
  cycles: 1000
  wall_time_s: 5784.5337386890005
  particles: 400
  scene: fig7
  program: ratchet 0.1.0
loading:
  P0: 9.6
  stress_unit: kPa
  P0_over_kn: 0.006
  P0_2d: 9600
  dsigma: 0.15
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
  first_cycle: 63
  last_cycle: 1000
  found: true
resilient:
  M_R: {value: 35.32789735352577, stderr: 0.0008047059345500177}
  zeta: {value: 0.15470123894560464, stderr: 1.2165776151783046e-05}
  M_R_kPa: {value: 339.1478145938474, stderr: 0.00772517697168017}
permanent:
  strain_rate: {value: 7.008115789864172e-08, stderr: 3.78016088770212e-11}
  rate_window: {first_cycle: 668, last_cycle: 1000}
  decay_exponent: {value: -0.07116845482346026, stderr: 0.03673172628721329}
  trend_window: {first_cycle: 341, last_cycle: 1000}
  regime: ratcheting
  note: constant strain rate 7.00812e-08 +- 3.78016e-11 per cycle over cycles 668-1000 (decay exponent -0.0711685 +- 0.0367317 over cycles 341-1000 (tolerance 0.2))
hysteresis:
  B_L: {value: 0.03429294889086565, stderr: 1.1189245295298558e-05}
  B_U: {value: 0.044151180704924534, stderr: 1.1188163040002213e-05}
  M_R_fit: {value: 35.54880798543221, stderr: 0.0006407478088105462}
  A_H_fit: 4.4124822897631966e-05
  A_H_paper_eq20: 5.5156028622039965e-05
  A_H_loop: 4.386904887743381e-05
  A_H_loop_stderr: 1.7410298739568657e-10
  n_points: 94738
  r2: 0.9999694753355376
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 63, last_cycle: 1000, cycles: 938}
  M_R_eq14: 35.32712288614187
  fixed_M_R:
    B_L: {value: 0.03429102487798193, stderr: 1.6893244512758323e-05}
    B_U: {value: 0.04414810840171869, stderr: 1.689160735651409e-05}
    M_R: 35.32712288614187
    A_H_fit: 4.412201246983159e-05
    A_H_paper_eq20: 5.515251558728949e-05
    n_points: 94738
    r2: 0.9999304206871164
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0010173174612765523
  sigma1_error_max: 0.01628148800031537
  sigma1_rms_error_max: 0.005094075318221263
energy:
  A_H_loop: {value: 4.390119818277143e-05, stderr: 1.745788459453305e-10}
  dissipated_energy_steady: 2.2628528328158374e-05
stages:
  - "compression: prepared at friction 0.1 (equilibrium: E_kin/E_el = 7.22818e-05, wall stress errors 0.00109977, 0.00107958, unbalanced force 0.00197127), then at friction 0.1: equilibrium: E_kin/E_el = 6.7278e-05, wall stress errors 0.00100686, 0.00107186, unbalanced force 0.00193568"
  - "cyclic: cycles done"
warnings: []
