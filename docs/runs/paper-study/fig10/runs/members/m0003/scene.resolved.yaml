name: fig10
seed: 2
sample:
  particles: 400
  mean_radius: 0.001
  radius_relative_std: 0.2
  radius_min: 0.5
  radius_max: 1.5
  initial_solid_fraction: 0.5
  aspect_ratio: 1
  density: 2650
  thickness: 1
material:
  normal_law: area
  kn: 1600000
  kt_over_kn: 0.33
  friction: 0.1
  normal_damping_time: 4000
  tangential_damping_time: 8
  wall_damping_time: 4000
numerics:
  integrator: gear5
  dt: 0.05
  skin: 0.2
walls:
  mass: 0.5
  damping_time: 100
loading:
  P0_over_kn: 0.001
  stages:
    - type: compression
      name: compression
      until:
        kinetic_energy_ratio: 1e-04
        wall_stress_error: 0.002
        unbalanced_force: 0.002
        max_time: 1e+06
        check_every: 10
      preparation:
        friction: 0.01
    - type: cyclic
      name: cyclic
      dsigma: 0.1
      period: 3000
      cycles: 1000
output:
  samples_per_cycle: 100
  sample_interval: 10
  checkpoint_every_cycles: 5
  particle_displacements: false
  contact_displacements: false
  mobilised_angle_histogram: false
  vtk_every_cycles: 0
  plots: false
analysis:
  shakedown_rate: 2.25e-08
  min_steady_cycles: 5
  max_decay_exponent: 0.2
program:
  name: ratchet
  version: 0.1.0
