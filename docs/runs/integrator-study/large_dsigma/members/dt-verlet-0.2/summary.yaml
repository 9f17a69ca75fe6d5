run:
  steps: 2263800
  cycles: 100
  wall_time_s: 30.563365995
  particles: 400
  scene: integrator-large-dsigma/dt-verlet-0.2
  program: ratchet 0.1.0
loading:
  P0: 0.2
  stress_unit: kPa
  P0_over_kn: 1e-04
  P0_2d: 200
  dsigma: 0.3
  period_ts: 2000
  mu: 0.1
  kt_over_kn: 0.33
  kn: 2e+06
  thickness: 1
  solid_fraction_start: 0.819523832010979
steady:
  first_cycle: 19
  last_cycle: 100
  found: true
resilient:
  M_R: {value: 199.92352306563987, stderr: 2.3714423539439493}
  zeta: {value: 0.610318892972566, stderr: 0.013093543676699286}
  M_R_kPa: {value: 39.984704613127974, stderr: 0.4742884707887899}
permanent:
  strain_rate: {value: 0.00015814298148508006, stderr: 4.326900621836964e-06}
  rate_window: {first_cycle: 68, last_cycle: 100}
  decay_exponent: {value: 0.2033405235189812, stderr: 0.28909518424822145}
  trend_window: {first_cycle: 35, last_cycle: 100}
  regime: undetermined
  note: strain rate 0.000158143 +- 4.3269e-06 per cycle, but whether it is steady is not resolved (decay exponent 0.203341 +- 0.289095 over cycles 35-100 (tolerance 0.2)); run more cycles
hysteresis:
  B_L: {value: 0.01721367439310018, stderr: 0.00013485175343856294}
  B_U: {value: 0.027724452260460306, stderr: 0.00013508319556705502}
  M_R_fit: {value: 209.51721787969083, stderr: 0.5303025675791674}
  A_H_fit: 0.00020222156994102215
  A_H_paper_eq20: 0.0002527769624262777
  A_H_loop: 0.00023067861214743428
  A_H_loop_stderr: 6.075064530459499e-06
  n_points: 16481
  r2: 0.9266137399708627
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 19, last_cycle: 100, cycles: 82}
  M_R_eq14: 189.9288043436224
  fixed_M_R:
    B_L: {value: 0.017276463186154556, stderr: 0.00014146927433672494}
    B_U: {value: 0.027746091549932097, stderr: 0.000141720231307535}
    M_R: 189.9288043436224
    A_H_fit: 0.00020260149631238998
    A_H_paper_eq20: 0.0002532518703904874
    n_points: 16481
    r2: 0.9192190649290296
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.70209e-05)", "cycle 2 left out: it recovers no strain on unloading (gamma_R = -0.000393144)"]
checks:
  energy_balance_error_max: 0.0004052014762157402
  sigma1_error_max: 0.19317191376166143
  sigma1_rms_error_max: 0.017894714362188542
energy:
  A_H_loop: {value: 0.00023082004132037723, stderr: 6.085646789363275e-06}
  dissipated_energy_steady: 0.00014468367783455378
stages:
  - "compression: equilibrium: E_kin/E_el = 9.98704e-05, wall stress errors 0.000118455, 0.000190093, unbalanced force 0.000785442"
  - "cyclic: cycles done"
warnings: []
