// Rayleigh-like hysteresis of the ratcheting loop (paper Sec. V, Eqs. 16-20; docs/design.md §4).
//
// Scaled variables of one cycle (stresses in units of P0, strains dimensionless):
//   gamma* = gamma_0 + gamma_R / 2 - gamma                      (Eq. 16)
//   q*     = dsigma / 2 - (sigma_2 - sigma_1) / P0              (Eq. 17)
// Branches, with h = dsigma / 2:
//   loading    gamma*_L = q* / M_R + B_L (h^2 - q*^2)           (Eq. 18)
//   unloading  gamma*_U = q* / M_R - B_U (h^2 - q*^2)           (Eq. 19)
// Loop area. The exact integral of the two branches is
//   A_H = int_{-h}^{h} (gamma*_L - gamma*_U) dq* = (B_L + B_U) (4/3) h^3 = (B_L + B_U) dsigma^3 / 6.
// The paper prints 5 (B_L + B_U) dsigma^3 / 24 (Eq. 20), 25 % more than the integral of its own
// branches; both are provided, under names that say which is which.
// Valid for one cycle of the steady ratcheting regime, -dsigma/2 <= q* <= dsigma/2 (the paper's
// Fig. 8; B_L, B_U >= 0, B_U > B_L in ratcheting). The quadratic form has an O(dsigma^3) error near
// q* -> 0 (paper, after Eq. 20), so it describes the loop shape, not the turning points.
#pragma once

namespace models {

// gamma*_L of Eq. 18.   p = {B_L}; inv_mr = 1 / M_R.
template <typename T>
T HysteresisLoading(const T& b_l, const T& inv_mr, double q_star, double dsigma) {
  const double h = 0.5 * dsigma;
  return inv_mr * q_star + b_l * (h * h - q_star * q_star);
}

// gamma*_U of Eq. 19.
template <typename T>
T HysteresisUnloading(const T& b_u, const T& inv_mr, double q_star, double dsigma) {
  const double h = 0.5 * dsigma;
  return inv_mr * q_star - b_u * (h * h - q_star * q_star);
}

// Exact area between the branches of Eqs. 18-19: (B_L + B_U) dsigma^3 / 6.
inline double HysteresisAreaExact(double b_l, double b_u, double dsigma) {
  return (b_l + b_u) * dsigma * dsigma * dsigma / 6.0;
}

// The paper's printed Eq. 20: 5 (B_L + B_U) dsigma^3 / 24 (see the header comment).
inline double HysteresisAreaPaperEq20(double b_l, double b_u, double dsigma) {
  return 5.0 * (b_l + b_u) * dsigma * dsigma * dsigma / 24.0;
}

}  // namespace models
