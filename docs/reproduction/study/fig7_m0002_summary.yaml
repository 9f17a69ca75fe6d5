run:
  steps: 18155800
  cycles: 300
  wall_time_s: 860.20779894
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
  solid_fraction_start: 0.8776243557239501
preparation:
  friction: 0.21147425268811282
  trials: 0
steady:
  first_cycle: 66
  last_cycle: 300
  found: true
resilient:
  M_R: {value: 37.146805804861664, stderr: 0.002657091779708147}
  zeta: {value: 0.12054734932540236, stderr: 3.119018919322061e-05}
  M_R_kPa: {value: 356.609335726672, stderr: 0.025508081085198208}
permanent:
  strain_rate: {value: 1.7786632026219694e-08, stderr: 2.138372319996661e-10}
  rate_window: {first_cycle: 201, last_cycle: 300}
  decay_exponent: {value: 1.53559451190324, stderr: 0.5542831095214793}
  trend_window: {first_cycle: 101, last_cycle: 300}
  regime: shakedown
  note: strain rate 1.77866e-08 +- 2.13837e-10 per cycle over cycles 201-300 is below 2.25e-08 or not two standard errors above zero
hysteresis:
  B_L: {value: 0.024828293708037817, stderr: 1.634397543983612e-05}
  B_U: {value: 0.03855829866846271, stderr: 1.6342594952005942e-05}
  M_R_fit: {value: 37.263719429227024, stderr: 0.0006855574569351763}
  A_H_fit: 1.0564432062750089e-05
  A_H_paper_eq20: 1.3205540078437611e-05
  A_H_loop: 1.0610710786905936e-05
  A_H_loop_stderr: 1.0680590082286129e-08
  n_points: 23735
  r2: 0.9999919892379872
  residual_space: linear
  dsigma: 0.1
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 66, last_cycle: 300, cycles: 235}
  M_R_eq14: 37.14577097802567
  fixed_M_R:
    B_L: {value: 0.024827603672959678, stderr: 2.4543808006688025e-05}
    B_U: {value: 0.038556691231409354, stderr: 2.4541731672556053e-05}
    M_R: 37.14577097802567
    A_H_fit: 1.0564049150728173e-05
    A_H_paper_eq20: 1.3205061438410215e-05
    n_points: 23735
    r2: 0.9999819340566818
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
checks:
  energy_balance_error_max: 0.0018229383748796983
  sigma1_error_max: 0.04294445704063432
  sigma1_rms_error_max: 0.0046584427531420995
energy:
  A_H_loop: {value: 1.0617657036209516e-05, stderr: 1.072063506509e-08}
  dissipated_energy_steady: 5.6238526823354985e-06
stages:
  - "compression: prepared at friction 0.211474 (equilibrium: E_kin/E_el = 6.49117e-05, wall stress errors 0.000920562, 0.00145354, unbalanced force 0.00197159), then at friction 0.1: equilibrium: E_kin/E_el = 5.66797e-05, wall stress errors 0.000592394, 0.00111213, unbalanced force 0.00183643"
  - "cyclic: cycles done"
warnings: []
