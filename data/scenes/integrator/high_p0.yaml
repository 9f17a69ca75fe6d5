# The integrator study of issue 14 (docs/numerics.md, "The integrator study"): the default scene at
# the highest confining pressure of the paper, P0 = 1e-2 k_n (Figs. 9a, 12): overlaps 100 x larger,
# the stiffest contacts of the Fig. 7-15 scenes. Run by data/scenes/integrator/run_study.sh with
# `ratchet study convergence`; the rungs of each integrator's dt ladder (and Gear-5's t0 ladder)
# cycle one compressed packing (docs/sweeps.md, "Shared compressions"). 100 cycles instead of 40 so
# that the noise of a run is below 1 %.
name: integrator-high-p0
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
  P0_over_kn: 1.0e-2
  stages:
    - type: compression
      ramp_time: 2000          # P0 raised over 2000 t_s: without it the walls overlap disks by half a radius
      until: {kinetic_energy_ratio: 1.0e-4, wall_stress_error: 2.0e-3, unbalanced_force: 2.0e-3}
    - type: cyclic
      dsigma: 0.14
      period: 2000             # t0 [t_s]
      cycles: 100             # a cycle-to-cycle error of M_R, zeta near 0.1 %, B_L, B_U near 0.5 %
output:
  samples_per_cycle: 200
  checkpoint_every_cycles: 5
