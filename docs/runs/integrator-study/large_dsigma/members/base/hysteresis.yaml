source: "/work/runs/integrator-study/large_dsigma/members/base"
hysteresis:
  B_L: {value: 0.017635260592059145, stderr: 0.00013954886436370298}
  B_U: {value: 0.027923917296009293, stderr: 0.00014018495421094478}
  M_R_fit: {value: 208.2858061200321, stderr: 0.5433575266642201}
  A_H_fit: 0.00020501630049630796
  A_H_paper_eq20: 0.0002562703756203849
  A_H_loop: 0.00023405209627521458
  A_H_loop_stderr: 6.130811472482124e-06
  n_points: 16682
  r2: 0.9218063895023759
  residual_space: linear
  dsigma: 0.3
  dsigma_source: summary.yaml loading.dsigma
  loop_centre: eq16
  window: {first_cycle: 18, last_cycle: 100, cycles: 83}
  M_R_eq14: 188.0571805186237
  fixed_M_R:
    B_L: {value: 0.017704154122809797, stderr: 0.00014647398427632802}
    B_U: {value: 0.02795015171297133, stderr: 0.00014715067219567407}
    M_R: 188.0571805186237
    A_H_fit: 0.0002054443762610151
    A_H_paper_eq20: 0.0002568054703262688
    n_points: 16682
    r2: 0.9138355852111959
    residual_space: linear
    warnings: []
  cycles_table: hysteresis_cycles.csv
  plot: hysteresis_loop.png
  warnings: ["cycle 1 left out: it recovers no strain on unloading (gamma_R = -3.71239e-05)", "cycle 2 left out: it recovers no strain on unloading (gamma_R = -0.00048744)"]
