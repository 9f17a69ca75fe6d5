source: "/work/runs/integrator-study/large_dsigma/members/dt-verlet-0.1"
hysteresis:
  B_L: {value: 0.01646540581619076, stderr: 0.00012597136998862275}
  B_U: {value: 0.026677850226336407, stderr: 0.0001261099285409788}
  M_R_fit: {value: 213.5504085814533, stderr: 0.5132572084268683}
  A_H_fit: 0.00019414465219137221
  A_H_paper_eq20: 0.0002426808152392153
  A_H_loop: 0.00021969700363662728
  A_H_loop_stderr: 5.591619228715545e-06
  n_points: 16682
  r2: 0.9320993381865761
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.24596636369313
  fixed_M_R:
    B_L: {value: 0.016511539212278672, stderr: 0.0001329841553147386}
    B_U: {value: 0.026678332626762162, stderr: 0.00013313509846363426}
    M_R: 193.24596636369313
    A_H_fit: 0.00019435442327568373
    A_H_paper_eq20: 0.00024294302909460465
    n_points: 16682
    r2: 0.924319042742139
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.70892e-05)", "cycle 5 left out: it recovers no strain on unloading (gamma_R = -0.000131873)"]
