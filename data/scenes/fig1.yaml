# Paper Fig. 1 (and Figs. 2, 3, 4, 8): 400 disks, Delta sigma = 0.14, P0 = 1e-4 k_n,
# k_n = 2e6 N/m, t0 = 1e5 t_s, 1000 cycles. At LAMMPS-like speed this is about a day; it is
# here to reproduce the paper, not for the tests. Interpretations (docs/validation.md):
#  - friction, k_t/k_n and the damping times are not given for Fig. 1; the Fig. 6 values
#    (mu = 0.1, 1/gamma_n = 400 t_s, 1/gamma_t = 80 t_s) and k_t/k_n = 0.33 (Figs. 7, 10) are used;
#  - the radii: mean 0.1 L0 with "variance 0.36" cannot describe 400 disks in a box of side L0
#    (docs/design.md §1); a relative standard deviation of 0.2, truncated to [0.5, 1.5] mean radii, is used;
#  - t_s = sqrt(m_mean / k_n) (the paper's printed formula is a frequency).
name: fig1
seed: 1
sample: {particles: 400, radius_relative_std: 0.2, initial_solid_fraction: 0.5}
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
  P0_over_kn: 1.0e-4
  stages:
    - type: compression
    - {type: cyclic, dsigma: 0.14, period: 1.0e5, cycles: 1000}
output:
  samples_per_cycle: 200
  checkpoint_every_cycles: 10
  particle_displacements: true     # Fig. 4
  contact_displacements: true      # Fig. 3
  mobilised_angle_histogram: true
