// Resilient-modulus models of unbound granular materials, templated on the scalar type so that
// the same equation runs with double and with ceres::Jet (automatic differentiation).
//
// Stress invariants (triaxial test, compression positive; DESIGN §5):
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

// k-theta model (Hicks & Monismith 1971; paper Eq. 24):
//   M_R = k (theta / eta)^n,        p = {k, n}
// k in stress units, n dimensionless (granular bases: 0.3-0.7), eta the normalising stress.
// Valid for theta > 0.
template <typename T>
T KTheta(const T* p, double theta, double eta) {
  using std::pow;
  return p[0] * pow(T(theta / eta), p[1]);
}

// Unnormalised k-theta form used by KENLAYER: M_R = K1 theta^K2 (K1 in [stress]^(1-K2)).
template <typename T>
T KThetaUnnormalised(const T* p, double theta) {
  using std::pow;
  return p[0] * pow(T(theta), p[1]);
}

// Uzan model (Uzan 1985; paper Eq. 26):
//   M_R = k (theta / eta)^n (sigma_d / eta)^m,    p = {k, n, m}
// With m == n (Tam & Brown 1988) use UzanEqualExponents. Valid for theta > 0, sigma_d > 0.
template <typename T>
T Uzan(const T* p, double theta, double sigma_d, double eta) {
  using std::pow;
  return p[0] * pow(T(theta / eta), p[1]) * pow(T(sigma_d / eta), p[2]);
}

// Uzan with one exponent: M_R = k (theta sigma_d / eta^2)^n,    p = {k, n}.
template <typename T>
T UzanEqualExponents(const T* p, double theta, double sigma_d, double eta) {
  using std::pow;
  return p[0] * pow(T(theta * sigma_d / (eta * eta)), p[1]);
}

// Unnormalised Uzan form (GT-PAVE): M_R = K1 theta^K2 sigma_d^K3.
template <typename T>
T UzanUnnormalised(const T* p, double theta, double sigma_d) {
  using std::pow;
  return p[0] * pow(T(theta), p[1]) * pow(T(sigma_d), p[2]);
}

// Witczak-Uzan "universal" model (Witczak & Uzan 1988):
//   M_R = k1 p_a (theta / p_a)^k2 (tau_oct / p_a)^k3,    p = {k1, k2, k3}. Valid for tau_oct > 0.
template <typename T>
T WitczakUzan(const T* p, double theta, double tau_oct, double p_a) {
  using std::pow;
  return p[0] * p_a * pow(T(theta / p_a), p[1]) * pow(T(tau_oct / p_a), p[2]);
}

// MEPDG generalized model (NCHRP 1-37A, 2004, Part 2 Ch. 2):
//   M_R = k1 p_a (theta / p_a)^k2 (tau_oct / p_a + 1)^k3,    p = {k1, k2, k3}
// k1 > 0; typically k2 >= 0 and k3 <= 0 (not enforced: DESIGN §5). Valid for theta > 0.
template <typename T>
T Mepdg(const T* p, double theta, double tau_oct, double p_a) {
  using std::pow;
  return p[0] * p_a * pow(T(theta / p_a), p[1]) * pow(T(tau_oct / p_a + 1.0), p[2]);
}

// NCHRP 1-28A harmonized model (Andrei et al. 2004, NCHRP Project 1-28A final report):
//   M_R = k1 p_a ((theta - 3 k6) / p_a)^k2 (tau_oct / p_a + k7)^k3,  p = {k1, k2, k3, k6, k7}
// k6 <= 0 (an apparent tensile strength shift), k7 >= 1. Valid while theta - 3 k6 > 0.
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

}  // namespace models
