# The built-in sweep of `ratchet demo` (embedded in the program; `ratchet demo` writes it to
# DIR/demo-sweep.yaml): 3 confining pressures x 3 deviatoric amplitudes on the default scene
# (N = 400), the run matrix that k-theta, Uzan and MEPDG calibrations need. k_n = 1e8 N/m on
# disks 1 m thick puts P0 at 20, 50 and 100 kPa (AASHTO T 307 confining stresses are
# 20.7-137.9 kPa); the loading period and the number of cycles are cut so that the nine runs take
# a few minutes on two cores (docs/validation.md: what that costs in accuracy).
name: demo
base: default
overrides:
  material.kn: 1.0e8
  loading.stages[1].period: 1000
  loading.stages[1].cycles: 20
  output.plots: false
  output.checkpoint_every_cycles: 5
axes:
  - key: loading.P0_over_kn
    values: [2.0e-4, 5.0e-4, 1.0e-3]
  - key: loading.stages[1].dsigma
    values: [0.10, 0.20, 0.30]
mode: grid
