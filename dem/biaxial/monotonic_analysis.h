// What a monotonic (strain-controlled) stage measures: the per-sample points and the strength,
// stiffness and dilatancy read from them (docs/scenes.md, "Monotonic loading"; docs/design.md §2).
//
// Conventions (compression positive, stresses in units of P0, angles in degrees):
//   eps_a = (H0 - H) / H0, eps_l = (W0 - W) / W0   axial (vertical) and lateral strains, H0 x W0
//                                                  the box at the start of the stage
//   eps_v = eps_a + eps_l                          volumetric (area) strain; < 0 is dilation
//   gamma = eps_a - eps_l                          shear strain (the paper's Eq. 13 form)
//   q = sigma_2 - sigma_1,  p = (sigma_1 + sigma_2) / 2   2D deviator and mean stress
//   sin phi = q / (2 p) = (sigma_2 - sigma_1) / (sigma_2 + sigma_1)   mobilised friction angle of
//                                                  2D Mohr-Coulomb (sigma_2 the major stress)
//   sin psi = -d eps_v / d gamma                   dilatancy angle (plane strain: Bolton 1986,
//                                                  Geotechnique 36:65); > 0 dilates
// Inertial number (GDR MiDi, Eur. Phys. J. E 14, 341 (2004); da Cruz et al., Phys. Rev. E 72,
// 021309 (2005)): I = eps_a' d sqrt(rho / P), d the mean diameter, rho the grain density, P the
// mean stress (3D-equivalent, p / thickness). With t_s = sqrt(rho t pi r^2 / k_n) (design §1)
// this is I = 2 (eps_a' t_s) / sqrt(pi p / k_n): it depends only on the rate in 1/t_s and the
// dimensionless pressure. Quasi-static: I < 1e-3 (da Cruz et al. 2005 measure the friction
// coefficient mu(I) = mu_min + b I with b of order 1, so below 1e-3 the stress ratio is within
// about 1e-3 of its quasi-static value).
#pragma once

#include <string>
#include <vector>

#include "dem/biaxial/estimate.h"

namespace biaxial {

// I of a strain rate [1/t_s] at a mean stress p / k_n [-] (see above).
double InertialNumber(double strain_rate_per_ts, double p_over_kn);

// One sample of a monotonic stage (the rows of timeseries.csv in it).
struct MonotonicPoint {
  int stage = 0;                // index of the stage in BiaxialDef::stages
  double eps_a = 0;             // axial strain since the stage start [-]
  double eps_v = 0;             // volumetric strain eps_a + eps_l [-]
  double sigma1 = 0;            // lateral wall stress [P0]
  double q = 0;                 // sigma_2 - sigma_1 [P0]
  double p = 0;                 // (sigma_1 + sigma_2) / 2 [P0]
  double friction_angle = 0;    // mobilised friction angle phi [deg]
  double inertial_number = 0;   // I at this sample's p [-]
};

// The results of one monotonic stage. Every value that cannot be measured is NaN with the
// reason in the matching *_reason (never a silent default).
struct MonotonicResult {
  int stage = -1;
  int points = 0;
  double axial_strain = kNaN;          // reached at the end of the stage [-]
  // The final window: the samples of the last fifth of the axial strain, eps_a >= 0.8 eps_end.
  double final_window_from = kNaN;     // eps_a where it starts [-]
  // Change of phi across the final window [deg]: the least-squares slope of the means of five
  // consecutive blocks of its samples times its width, and whether the window is steady:
  // |change| <= max(2 standard errors, 2 % of the mean).
  Estimate final_window_change;
  bool final_window_steady = false;
  // Peak: the largest phi of the running mean of phi over eps_a +- 2.5 % of the stage's axial
  // strain (the first, if several); none when it lies in a final window that still rises.
  double friction_angle_peak = kNaN;   // [deg]
  double axial_strain_at_peak = kNaN;  // [-]
  double q_peak = kNaN;                // running mean of q there [P0]
  std::string peak_reason;
  // Residual: the mean phi over a steady final window, with the standard error of its five
  // block means.
  Estimate friction_angle_residual;    // [deg]
  std::string residual_reason;
  // Secant modulus to half the peak deviator increment: E50 = (dq_peak / 2) / eps_50 [P0].
  double E50 = kNaN;
  std::string E50_reason;
  // Initial tangent modulus: least-squares slope of q against eps_a from the start to the first
  // sample where q - q0 reaches 20 % of its largest value over the stage [P0].
  Estimate initial_modulus;
  std::string initial_modulus_reason;
  // Dilatancy angle psi [deg] from the least-squares slope of eps_v against gamma: around the
  // peak (eps_a within +- 5 % of the stage's axial strain of the strain at peak) and over the
  // final window. The error is the slope's, mapped through asin.
  Estimate dilatancy_angle_peak;
  std::string dilatancy_peak_reason;
  Estimate dilatancy_angle_residual;
  std::string dilatancy_residual_reason;
  double inertial_number_max = kNaN;  // over the samples [-]
  double sigma1_error_max = kNaN;     // max |sigma_1 / P0 - 1| over the samples [-]
};

// Analyses the points of one stage (in order; the first is the stage start, eps_a = 0).
MonotonicResult AnalyseMonotonic(const std::vector<MonotonicPoint>& points);

// The points of the last monotonic stage of `all` (empty when none ran).
std::vector<MonotonicPoint> LastMonotonicStage(const std::vector<MonotonicPoint>& all);

}  // namespace biaxial
