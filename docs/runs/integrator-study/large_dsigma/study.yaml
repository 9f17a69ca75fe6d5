study: convergence
scene: integrator-large-dsigma
tolerance: 0.01
ladders:
  integrators: [gear5, verlet]
  dt_fractions: [0.8, 0.4, 0.2, 0.1]
  t0_factors: [1, 2, 4, 8]
  n_factors: [1]
  replicas: 2
  seeds_per_rung: 1
results: [M_R, zeta, B_L, B_U, A_H_fit, strain_rate]
cases:
  - {id: base, integrator: gear5, dt: 0.05, t0: 2000, particles: 400, seed: 1}
  - {id: seed-2, integrator: gear5, dt: 0.05, t0: 2000, particles: 400, seed: 2}
  - {id: dt-gear5-0.8, integrator: gear5, dt: 0.06, t0: 2000, particles: 400, seed: 1}
  - {id: dt-gear5-0.4, integrator: gear5, dt: 0.03, t0: 2000, particles: 400, seed: 1}
  - {id: dt-gear5-0.2, integrator: gear5, dt: 0.015, t0: 2000, particles: 400, seed: 1}
  - {id: dt-gear5-0.1, integrator: gear5, dt: 0.0075, t0: 2000, particles: 400, seed: 1}
  - {id: dt-verlet-0.8, integrator: verlet, dt: 0.4, t0: 2000, particles: 400, seed: 1}
  - {id: dt-verlet-0.4, integrator: verlet, dt: 0.2, t0: 2000, particles: 400, seed: 1}
  - {id: dt-verlet-0.2, integrator: verlet, dt: 0.1, t0: 2000, particles: 400, seed: 1}
  - {id: dt-verlet-0.1, integrator: verlet, dt: 0.05, t0: 2000, particles: 400, seed: 1}
  - {id: t0-x2, integrator: gear5, dt: 0.05, t0: 4000, particles: 400, seed: 1}
  - {id: t0-x4, integrator: gear5, dt: 0.05, t0: 8000, particles: 400, seed: 1}
  - {id: t0-x8, integrator: gear5, dt: 0.05, t0: 16000, particles: 400, seed: 1}
