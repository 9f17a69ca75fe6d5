// Resilient-modulus models of unbound granular materials, templated on the scalar type so that
// the same equation runs with double and with ceres::Jet (automatic differentiation).
//
// Stress invariants (triaxial test, compression positive; docs/design.md §5):
//   bulk stress          theta   = sigma_1 + sigma_2 + sigma_3 = sigma_d + 3 sigma_3
//   octahedral shear     tau_oct = (sqrt(2) / 3) sigma_d
//   deviatoric stress    sigma_d = sigma_1 - sigma_3
// All stresses and moduli in one consistent unit (the normalising stress p_a or eta carries it).
// The 2D biaxial mapping onto theta and tau_oct is stated in docs/models.md.
//
// Parameter blocks are arrays so that Ceres can treat each model's coefficients as one block.
#pragma once

#include <cmath>

#include "models/units.h"

namespace models {

// kAtmosphericPressureKPa (101.325 kPa) and AtmosphericPressure(unit) are in models/units.h.

// Bulk stress theta = sigma_d + 3 sigma_3 of a triaxial state.
template <typename T>
T BulkStressTriaxial(const T& sigma3, const T& sigma_d) {
  return sigma_d + 3.0 * sigma3;
}

// Octahedral shear stress tau_oct = (sqrt 2 / 3) sigma_d of a triaxial state.
template <typename T>
T OctahedralShearTriaxial(const T& sigma_d) {
  return (std::sqrt(2.0) / 3.0) * sigma_d;
}

// k-theta model (Hicks & Monismith 1971; Seed et al. 1967; paper Eq. 24, theta per Eq. 25):
//   M_R = k (theta / eta)^n,        p = {k, n}
// k in the unit of M_R (the modulus at theta = eta), n dimensionless (granular bases typically
// 0.3-0.7; the paper's DEM: 0.34 +- 0.02), eta the normalising stress in the unit of theta.
// Valid for theta > 0, within the bulk-stress range of the data (a power law has no upper bound;
// the model ignores shear softening, so it overpredicts near failure).
template <typename T>
T KTheta(const T* p, double theta, double eta) {
  using std::pow;
  return p[0] * pow(T(theta / eta), p[1]);
}

// Unnormalised k-theta form used by KENLAYER (Huang 2004, Pavement Analysis and Design,
// Sec. 3.1): M_R = K1 theta^K2, p = {K1, K2}. K1 carries [stress]^(1-K2): it is valid only in the
// unit it was fitted in (models/coefficients.h converts). Valid for theta > 0.
template <typename T>
T KThetaUnnormalised(const T* p, double theta) {
  using std::pow;
  return p[0] * pow(T(theta), p[1]);
}

// Uzan model (Uzan 1985; paper Eq. 26):
//   M_R = k (theta / eta)^n (sigma_d / eta)^m,    p = {k, n, m}
// k in the unit of M_R, n, m dimensionless (m usually <= 0 for granular materials).
// Paper Eq. 26 writes the deviator term as dsigma, the cyclic deviator amplitude; in the triaxial
// test that is sigma_d. With m == n (paper, after Eq. 26, Ref. 38) use UzanEqualExponents.
// Valid for theta > 0, sigma_d > 0 (M_R -> 0 or infinity as sigma_d -> 0 unless m == 0).
template <typename T>
T Uzan(const T* p, double theta, double sigma_d, double eta) {
  using std::pow;
  return p[0] * pow(T(theta / eta), p[1]) * pow(T(sigma_d / eta), p[2]);
}

// Uzan with one exponent (paper after Eq. 26): M_R = k (theta sigma_d / eta^2)^n,  p = {k, n}.
// Valid for theta > 0, sigma_d > 0.
template <typename T>
T UzanEqualExponents(const T* p, double theta, double sigma_d, double eta) {
  using std::pow;
  return p[0] * pow(T(theta * sigma_d / (eta * eta)), p[1]);
}

// Unnormalised Uzan form (Uzan 1985; the K1 K2 K3 of GT-PAVE cards): M_R = K1 theta^K2 sigma_d^K3,
// p = {K1, K2, K3}. K1 carries [stress]^(1-K2-K3). Valid for theta > 0, sigma_d > 0.
template <typename T>
T UzanUnnormalised(const T* p, double theta, double sigma_d) {
  using std::pow;
  return p[0] * pow(T(theta), p[1]) * pow(T(sigma_d), p[2]);
}

// Witczak-Uzan "universal" model (Witczak & Uzan 1988):
//   M_R = k1 p_a (theta / p_a)^k2 (tau_oct / p_a)^k3,    p = {k1, k2, k3}
// k1 dimensionless (M_R in units of p_a). With the triaxial tau_oct = (sqrt 2 / 3) sigma_d this is
// the Uzan model with eta = p_a and k = k1 p_a (sqrt 2 / 3)^k3. Valid for theta > 0, tau_oct > 0.
template <typename T>
T WitczakUzan(const T* p, double theta, double tau_oct, double p_a) {
  using std::pow;
  return p[0] * p_a * pow(T(theta / p_a), p[1]) * pow(T(tau_oct / p_a), p[2]);
}

// MEPDG generalized model (NCHRP 1-37A, 2004, Part 2 Ch. 2):
//   M_R = k1 p_a (theta / p_a)^k2 (tau_oct / p_a + 1)^k3,    p = {k1, k2, k3}
// k1 > 0 dimensionless (M_R in units of p_a); typically k2 >= 0 and k3 <= 0 (not enforced:
// docs/design.md §5). The "+ 1" keeps the shear term finite at tau_oct = 0 (isotropic states).
// Valid for theta > 0, tau_oct >= 0; with k3 = 0 it is the k-theta model with eta = p_a.
template <typename T>
T Mepdg(const T* p, double theta, double tau_oct, double p_a) {
  using std::pow;
  return p[0] * p_a * pow(T(theta / p_a), p[1]) * pow(T(tau_oct / p_a + 1.0), p[2]);
}

// NCHRP 1-28A harmonized model (Andrei et al. 2004, NCHRP Project 1-28A final report):
//   M_R = k1 p_a ((theta - 3 k6) / p_a)^k2 (tau_oct / p_a + k7)^k3,  p = {k1, k2, k3, k6, k7}
// k6 <= 0 (a stress: the shift of theta by an apparent tensile strength), k7 >= 1
// (dimensionless). With k6 = 0, k7 = 1 it is the MEPDG model. Valid while theta - 3 k6 > 0 and
// tau_oct / p_a + k7 > 0.
template <typename T>
T Nchrp128a(const T* p, double theta, double tau_oct, double p_a) {
  using std::pow;
  return p[0] * p_a * pow((T(theta) - 3.0 * p[3]) / p_a, p[1]) * pow(T(tau_oct / p_a) + p[4], p[2]);
}

// Second-order polynomial in the deviatoric stress amplitude (paper Sec. VII.B):
//   y = a + b x + c x^2,   p = {a, b, c}.  Used for zeta(dsigma) and M_R(dsigma).
template <typename T>
T Quadratic(const T* p, double x) {
  return p[0] + p[1] * x + p[2] * (x * x);
}

// Poisson ratio against the deviatoric amplitude (paper Sec. VII.B, Fig. 13, after Ref. 36):
//   nu = a + b dsigma + c dsigma^2,   p = {a, b, c}
// Paper (2D DEM, dsigma in units of P0): a = 0.336, b = -0.208, c = 3.061. Valid only over the
// dsigma range it was fitted on (paper: 0.02 <= dsigma <= 0.3); a Poisson ratio above 0.5 from
// extrapolation is not physical for an isotropic elastic layer.
template <typename T>
T PoissonRatioQuadratic(const T* p, double dsigma) {
  return Quadratic(p, dsigma);
}

// Poisson ratio against the principal stress ratio (Hicks & Monismith 1971):
//   nu = A0 + A1 r + A2 r^2 + A3 r^3,   r = sigma_1 / sigma_3,   p = {A0, A1, A2, A3}
// Valid for sigma_3 > 0 over the range of r tested (r < 1 + the failure ratio).
template <typename T>
T PoissonRatioStressRatioCubic(const T* p, double stress_ratio) {
  const double r = stress_ratio;
  return p[0] + p[1] * r + p[2] * (r * r) + p[3] * (r * r * r);
}

// Resilient modulus against the deviatoric amplitude (paper Sec. VII.B, Fig. 13):
//   M_R = a + b dsigma + c dsigma^2,   p = {a, b, c}
// Paper (M_R and dsigma in units of P0): a = 335.7, b = -316.8, c = 229.1. Valid over the fitted
// dsigma range only (the parabola has a minimum at dsigma = -b / 2c, 0.69 for the paper's values).
template <typename T>
T ResilientModulusQuadratic(const T* p, double dsigma) {
  return Quadratic(p, dsigma);
}

}  // namespace models
