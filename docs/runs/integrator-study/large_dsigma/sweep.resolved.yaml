name: convergence-integrator-large-dsigma
source: ""
base: integrator-large-dsigma
mode: zip
axes:
  - key: numerics.integrator
    values: [gear5, gear5, gear5, gear5, gear5, gear5, gear5, gear5, gear5, gear5, gear5, gear5, gear5]
  - key: numerics.dt
    values: [0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05]
  - key: sample.particles
    values: [400, 400, 400, 400, 400, 400, 400, 400, 400, 400, 400, 400, 400]
  - key: seed
    values: [1, 2, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
  - key: loading.stages[1].period
    values: [2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 2000, 4000, 8000, 16000]
  - key: loading.stages[1].dt
    values: [0.05, 0.05, 0.06, 0.03, 0.015, 0.0075, 0.4, 0.2, 0.1, 0.05, 0.05, 0.05, 0.05]
  - key: loading.stages[1].integrator
    values: [gear5, gear5, gear5, gear5, gear5, gear5, verlet, verlet, verlet, verlet, gear5, gear5, gear5]
replicas: 1
base_scene:
  name: integrator-large-dsigma
  seed: 1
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
    kn: 2e+06
    kt_over_kn: 0.33
    friction: 0.1
    normal_damping_time: 400
    tangential_damping_time: 80
    wall_damping_time: 400
  numerics:
    integrator: gear5
    dt: 0.05
    skin: 0.2
  walls:
    mass: 0.5
    damping_time: 100
  loading:
    P0_over_kn: 1e-04
    stages:
      - type: compression
        name: compression
        until:
          kinetic_energy_ratio: 1e-04
          wall_stress_error: 0.002
          unbalanced_force: 0.002
          max_time: 1e+06
          check_every: 10
      - type: cyclic
        name: cyclic
        dsigma: 0.3
        period: 2000
        cycles: 100
  output:
    samples_per_cycle: 200
    sample_interval: 10
    checkpoint_every_cycles: 5
    particle_displacements: false
    contact_displacements: false
    mobilised_angle_histogram: false
    vtk_every_cycles: 0
    plots: true
  analysis:
    shakedown_rate: 2.25e-08
    min_steady_cycles: 5
    max_decay_exponent: 0.2
  program:
    name: ratchet
    version: 0.1.0
members:
  - {id: base, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.05, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
  - {id: seed-2, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 2, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.05, "loading.stages[1].integrator": gear5, replica: 0, seed: 2}
  - {id: dt-gear5-0.8, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.06, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
  - {id: dt-gear5-0.4, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.03, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
  - {id: dt-gear5-0.2, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.015, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
  - {id: dt-gear5-0.1, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.0075, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
  - {id: dt-verlet-0.8, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.4, "loading.stages[1].integrator": verlet, replica: 0, seed: 1}
  - {id: dt-verlet-0.4, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.2, "loading.stages[1].integrator": verlet, replica: 0, seed: 1}
  - {id: dt-verlet-0.2, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.1, "loading.stages[1].integrator": verlet, replica: 0, seed: 1}
  - {id: dt-verlet-0.1, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 2000, "loading.stages[1].dt": 0.05, "loading.stages[1].integrator": verlet, replica: 0, seed: 1}
  - {id: t0-x2, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 4000, "loading.stages[1].dt": 0.05, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
  - {id: t0-x4, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 8000, "loading.stages[1].dt": 0.05, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
  - {id: t0-x8, numerics.integrator: gear5, numerics.dt: 0.05, sample.particles: 400, seed: 1, "loading.stages[1].period": 16000, "loading.stages[1].dt": 0.05, "loading.stages[1].integrator": gear5, replica: 0, seed: 1}
program: {name: ratchet, version: 0.1.0}
