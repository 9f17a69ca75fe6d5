# A monotonic (strain-controlled) test of a realistic granular base: the default scene's
# N = 400 disks and P0 = 1e-4 k_n with Coulomb mu = 0.5 and rolling resistance mu_r = 0.5
# (material.rolling_friction: a contact torque capped at mu_r R_r f_n, docs/contact_laws.md,
# "Rolling resistance"), compacted dense (prepared at mu_p = 0.05, then brought to rest at the
# test friction), then loaded to 25 % axial strain at I = 9e-4 (docs/scenes.md, "Monotonic
# loading"). Disks with sliding friction alone peak near 20 deg whatever mu; rolling resistance
# stands in for the grains' angularity (Estrada et al., PRE 84, 011306, 2011). Measured strength
# (peak about 42 deg): docs/validation.md, "Monotonic strength". A few minutes on one core.
name: monotonic-base
seed: 1
sample:
  particles: 400
material:
  normal_law: area
  kn: 2.0e6                    # [N/m]
  kt_over_kn: 0.33
  friction: 0.5
  rolling_friction: 0.5        # mu_r: rolling torque <= mu_r R_r f_n, R_r = R_i R_j / (R_i + R_j)
loading:
  P0_over_kn: 1.0e-4
  stages:
    - type: compression
      preparation: {friction: 0.05}   # compact at mu_p = 0.05, then come to rest at mu = 0.5
    - type: monotonic
      strain_rate: 8.0e-6      # [1/t_s]: I = 2 x 8e-6 / sqrt(pi 1e-4) = 9.0e-4
      axial_strain: 0.25
      samples: 1000
