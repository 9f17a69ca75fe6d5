source: "/work/runs/tl_pi_high/members/m0001"
hysteresis:
  B_L: {value: 0.02700624680014785, stderr: 8.480563004179794e-06}
  B_U: {value: 0.03372829528398257, stderr: 8.48036795942871e-06}
  M_R_fit: {value: 36.11252893052171, stderr: 0.0005011553214247132}
  A_H_fit: 3.4163179922323356e-05
  A_H_paper_eq20: 4.27039749029042e-05
  A_H_loop: 3.4359206519647237e-05
  A_H_loop_stderr: 1.817200218669614e-08
  n_points: 99384
  r2: 0.9999809563602433
  residual_space: linear
  dsigma: 0.15
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 17, last_cycle: 1000, cycles: 984}
  M_R_eq14: 35.94285178528123
  fixed_M_R:
    B_L: {value: 0.027005434996021538, stderr: 1.2476357165800505e-05}
    B_U: {value: 0.033726878234847026, stderr: 1.2476069210420564e-05}
    M_R: 35.94285178528123
    A_H_fit: 3.416192619236356e-05
    A_H_paper_eq20: 4.270240774045445e-05
    n_points: 99384
    r2: 0.9999587826002952
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: []
