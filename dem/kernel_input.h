// dem/kernel_input.h  (internal to dem/)
// What the pair and wall kernels read and return (force_kernels.h, simd_pair_kernel.h): the
// disks' arrays, the integrator's step displacement, the contact model's constants, and the
// energy terms of one evaluation.
#pragma once

namespace dem::internal {

struct KernelInput {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict vx;
  const double* __restrict vy;
  const double* __restrict omega;
  const double* __restrict radius;
  const double* __restrict inv_radius;
  const double* __restrict mass;
  const double* __restrict inv_mass;
  // Step displacement of each DOF = u_scale * u*[k] (integrator.h).
  const double* __restrict ux;
  const double* __restrict uy;
  const double* __restrict uphi;
  double u_scale;
  double* __restrict fx;
  double* __restrict fy;
  double* __restrict torque;
  double k_n, k_t, mu, gamma_n, gamma_t;  // ContactModel, see contact_model.h for units
  double mu_wall, gamma_wall;
  double mu_r;  // rolling resistance mu_r [-] (rolling_law.h), read only by kRolling kernels
};

struct KernelOutput {
  double viscous_power = 0.0;  // [W/m] at this evaluation
  double friction = 0.0;       // sliding work this step [J/m]
};

}  // namespace dem::internal
