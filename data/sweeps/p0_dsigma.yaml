# Example sweep: 3 confining pressures x 3 deviatoric stress amplitudes on the built-in default
# scene (N = 400 disks, the Fig. 1 material of García-Rojo, Alonso-Marroquín & Herrmann 2005),
# the run matrix that k-theta, Uzan and MEPDG calibrations need (theta from P0 and dsigma).
#   ratchet sweep data/sweeps/p0_dsigma.yaml --out runs/p0_dsigma
#   ratchet calibrate runs/p0_dsigma --model k-theta --out material.yaml
# Every key: docs/sweeps.md. Nine members of about a minute each on one core.
name: p0-dsigma
base: default                    # the built-in scene (data/scenes/default.yaml)
overrides:
  sample.particles: 400
  output.plots: false            # the sweep's own tables are what calibration reads
axes:
  - key: loading.P0_over_kn      # confining pressure P0 / k_n (paper: 1e-4 ... 1e-2)
    values: [1.0e-4, 3.0e-4, 1.0e-3]
  - key: loading.stages[1].dsigma  # cyclic amplitude of sigma2, in units of P0 (Eq. 11)
    values: [0.10, 0.14, 0.20]
mode: grid                       # every combination: 9 members, first axis slowest
replicas: 1                      # seed = the scene's seed + replica index
