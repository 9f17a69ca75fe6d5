source: "/work/runs/integrator-study/large_dsigma/members/dt-gear5-0.2"
hysteresis:
  B_L: {value: 0.016471880629316624, stderr: 0.00012342838501836858}
  B_U: {value: 0.026118457913796845, stderr: 0.00012347137423937056}
  M_R_fit: {value: 215.79708505232273, stderr: 0.5113074576519726}
  A_H_fit: 0.00019165652344401058
  A_H_paper_eq20: 0.0002395706543050132
  A_H_loop: 0.00021722400753561768
  A_H_loop_stderr: 5.479044005238418e-06
  n_points: 16766
  r2: 0.9337387263583949
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.61388523025133
  fixed_M_R:
    B_L: {value: 0.016516389037768704, stderr: 0.0001317485161717254}
    B_U: {value: 0.02609288806508411, stderr: 0.00013179685928320242}
    M_R: 193.61388523025133
    A_H_fit: 0.00019174174696283763
    A_H_paper_eq20: 0.00023967718370354705
    n_points: 16766
    r2: 0.9244957825948326
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -5.5894e-05)", "cycle 5 left out: it recovers no strain on unloading (gamma_R = -0.00033298)"]
