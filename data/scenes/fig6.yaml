# Paper Fig. 6 (and Fig. 13): 400 disks, mu = 0.1, k_n = 2e6 N/m, 1/gamma_n = 4e2 t_s,
# 1/gamma_t = 8e1 t_s, P0 = 6e-4 k_n, 1000 cycles. The figure varies Delta sigma (up to 0.35);
# this scene is its Delta sigma = 0.14 member: sweep `loading.stages[1].dsigma` for the others
# (data/sweeps/). k_t/k_n is not given: 0.33 (Figs. 7, 10). t0 = 1e5 t_s as for Fig. 1.
name: fig6
seed: 1
sample: {particles: 400}
material:
  normal_law: area
  kn: 2.0e6
  kt_over_kn: 0.33
  friction: 0.1
  normal_damping_time: 400
  tangential_damping_time: 80
  wall_damping_time: 400
numerics: {integrator: gear5, dt: 0.05}
loading:
  P0_over_kn: 6.0e-4
  stages:
    - type: compression
    - {type: cyclic, dsigma: 0.14, period: 1.0e5, cycles: 1000}
output: {samples_per_cycle: 200, checkpoint_every_cycles: 10}
