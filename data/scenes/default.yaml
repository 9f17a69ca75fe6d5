# The built-in default scene of `ratchet demo` and the tests: N = 400 disks with the Fig. 1
# parameters of García-Rojo, Alonso-Marroquín & Herrmann (2005) (Delta sigma = 0.14,
# P0 = 1e-4 k_n, k_n = 2e6 N/m) and a loading period t0 short enough to finish in about a
# minute on one core (the paper uses t0 = 1e5 t_s; see docs/numerics.md for the error this costs).
# Every key, its units, default and valid range: docs/scenes.md.
name: default
seed: 1
sample:
  particles: 400
  mean_radius: 1.0e-3          # [m]
  radius_relative_std: 0.2     # std / mean of the Gaussian radii
  radius_min: 0.5              # truncation [mean radius]
  radius_max: 1.5
  initial_solid_fraction: 0.5  # loose random placement
  density: 2650                # [kg/m^3]
  thickness: 1.0               # [m]
material:
  normal_law: area             # Eq. 3: f_n = k_n A / (R_i + R_j)
  kn: 2.0e6                    # [N/m]
  kt_over_kn: 0.33
  friction: 0.1
  normal_damping_time: 400     # 1/gamma_n [t_s]
  tangential_damping_time: 80  # 1/gamma_t [t_s]
  wall_damping_time: 400       # 1/gamma_b [t_s]
numerics:
  integrator: gear5
  dt: 0.05                     # [t_s]
walls:
  mass: 0.5                    # [mean-disk masses per mean diameter of wall length]
  damping_time: 100            # [t_s]
loading:
  P0_over_kn: 1.0e-4
  stages:
    - type: compression
      until: {kinetic_energy_ratio: 1.0e-4, wall_stress_error: 2.0e-3, unbalanced_force: 2.0e-3}
    - type: cyclic
      dsigma: 0.14
      period: 2000             # t0 [t_s]
      cycles: 40
output:
  samples_per_cycle: 200
  checkpoint_every_cycles: 5
