source: "/work/runs/tl_pi_low/members/m0001"
hysteresis:
  B_L: {value: 0.028589353560690246, stderr: 1.1942008359157332e-05}
  B_U: {value: 0.03631450456202317, stderr: 1.1941743225314978e-05}
  M_R_fit: {value: 39.46539262078625, stderr: 0.0002809762537718721}
  A_H_fit: 1.3521637108898632e-06
  A_H_paper_eq20: 1.6902046386123288e-06
  A_H_loop: 1.3456772471193895e-06
  A_H_loop_stderr: 4.8122460071443973e-11
  n_points: 100596
  r2: 0.999994904480224
  residual_space: linear
  dsigma: 0.05
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 5, last_cycle: 1000, cycles: 996}
  M_R_eq14: 39.44958131710216
  fixed_M_R:
    B_L: {value: 0.02858923761498801, stderr: 1.2128604312845368e-05}
    B_U: {value: 0.036314285797110574, stderr: 1.212833457484491e-05}
    M_R: 39.44958131710216
    A_H_fit: 1.352156737752054e-06
    A_H_paper_eq20: 1.6901959221900674e-06
    n_points: 100596
    r2: 0.9999947439470046
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
