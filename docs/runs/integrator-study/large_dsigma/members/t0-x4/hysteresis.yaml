source: "/work/runs/integrator-study/large_dsigma/members/t0-x4"
hysteresis:
  B_L: {value: 0.009525315551523967, stderr: 2.6444287025655945e-05}
  B_U: {value: 0.013868936075076293, stderr: 2.643493792580802e-05}
  M_R_fit: {value: 271.96052326197383, stderr: 0.17859303162794993}
  A_H_fit: 0.00010527413231970114
  A_H_paper_eq20: 0.00013159266539962644
  A_H_loop: 0.00010696825541931489
  A_H_loop_stderr: 3.3520741027147816e-07
  n_points: 11859
  r2: 0.9956529911132138
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 42, last_cycle: 100, cycles: 59}
  M_R_eq14: 260.4542737694332
  fixed_M_R:
    B_L: {value: 0.009522474440758258, stderr: 3.10830484262875e-05}
    B_U: {value: 0.013865356149378854, stderr: 3.1072036008634466e-05}
    M_R: 260.4542737694332
    A_H_fit: 0.00010524523765561699
    A_H_paper_eq20: 0.00013155654706952123
    n_points: 11859
    r2: 0.9939936345837692
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -0.000459031)"]
