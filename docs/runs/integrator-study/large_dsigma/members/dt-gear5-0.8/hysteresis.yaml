source: "/work/runs/integrator-study/large_dsigma/members/dt-gear5-0.8"
hysteresis:
  B_L: {value: 0.016481364391952615, stderr: 0.00013776287479585578}
  B_U: {value: 0.026990391249712004, stderr: 0.0001384739915156251}
  M_R_fit: {value: 214.03856033100132, stderr: 0.5648168364594661}
  A_H_fit: 0.00019562290038749078
  A_H_paper_eq20: 0.0002445286254843634
  A_H_loop: 0.00022268766709070858
  A_H_loop_stderr: 6.574645747987121e-06
  n_points: 16765
  r2: 0.9189762729776116
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 193.72826121864264
  fixed_M_R:
    B_L: {value: 0.016545021994280287, stderr: 0.00014408915202549367}
    B_U: {value: 0.02700676733609478, stderr: 0.00014484207979359698}
    M_R: 193.72826121864264
    A_H_fit: 0.0001959830519866878
    A_H_paper_eq20: 0.00024497881498335974
    n_points: 16765
    r2: 0.9113466694317419
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -0.000112087)"]
