# A monotonic (strain-controlled) test of the paper's weak material: the default scene's
# N = 400 disks, mu = 0.1, k_t/k_n = 0.33, P0 = 1e-4 k_n (García-Rojo, Alonso-Marroquín &
# Herrmann 2005), compressed isotropically, then loaded to 15 % axial strain at
# I = 9e-4 (docs/scenes.md, "Monotonic loading"). Measured strength: docs/validation.md,
# "Monotonic strength". About 3 minutes on one core.
name: monotonic-weak
seed: 1
sample:
  particles: 400
material:
  normal_law: area
  kn: 2.0e6                    # [N/m]
  kt_over_kn: 0.33
  friction: 0.1
loading:
  P0_over_kn: 1.0e-4
  stages:
    - type: compression
    - type: monotonic
      strain_rate: 8.0e-6      # [1/t_s]: I = 2 x 8e-6 / sqrt(pi 1e-4) = 9.0e-4
      axial_strain: 0.15
      samples: 1000
