source: "/work/runs/integrator-study/large_dsigma/members/dt-verlet-0.2"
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
