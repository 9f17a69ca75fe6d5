# Paper Fig. 7 (and Fig. 9b): mu = 0.1, k_n = 1.6e6 N/m, k_t = 0.33 k_n, 1/gamma_n = 4e3 t_s,
# P0 = 6e-3 k_n. The caption's "damping coefficient gamma_t = 8 t_s" has the units of a time, so
# it is read as 1/gamma_t = 8 t_s. The figure varies Delta sigma; this is the Delta sigma = 0.2
# member (sweep `loading.stages[1].dsigma`). N is not given: 400 as in Fig. 6.
name: fig7
seed: 1
sample: {particles: 400}
material:
  normal_law: area
  kn: 1.6e6
  kt_over_kn: 0.33
  friction: 0.1
  normal_damping_time: 4000
  tangential_damping_time: 8
  wall_damping_time: 4000
numerics: {integrator: gear5, dt: 0.05}
loading:
  P0_over_kn: 6.0e-3
  stages:
    - type: compression
    - {type: cyclic, dsigma: 0.2, period: 1.0e5, cycles: 1000}
output: {samples_per_cycle: 200, checkpoint_every_cycles: 10}
