// Permanent-deformation laws of unbound granular materials, templated on the scalar type so that
// Ceres' Jet can differentiate them (coefficients T, data double).
//
//   PowerLaw              eps_p(N) = A N^b                                  (pavement practice)
//   TsengLytton           eps_p(N) = eps0 exp(-(rho / N)^beta)              (MEPDG)
//   StrainRateCombined    dgamma/dN = C (P0/k_n)^a1 dsigma^a2 mu^a3 (k_t/k_n)^a4   (paper Eq. 27)
//   StrainRatePower       dgamma/dN = C x^a, one factor at a time          (paper Eqs. 21-23)
//   ClassifyShakedown     range A / B / C from eps_p between cycles 3000 and 5000 (Werkmeister)
//
// Strains are dimensionless (not percent, not microstrain), N counts load cycles from 1.
#pragma once

#include <cmath>
#include <optional>
#include <string_view>

namespace models {

// Power law of permanent strain (Monismith, Ogawa & Freeme 1975; Sweere 1990 for granular
// bases):  eps_p = A N^b,   p = {A, b}
// A the permanent strain after the first cycle, b > 0 the growth exponent (granular materials
// typically 0.1-0.3). Valid for N >= 1 in a stable range (A or B); it never levels off, so it
// overpredicts shakedown (range A) material at large N.
template <typename T>
T PowerLaw(const T* p, double n_cycles) {
  using std::pow;
  return p[0] * pow(T(n_cycles), p[1]);
}

// Tseng & Lytton (1989), the MEPDG form for unbound layers (NCHRP 1-37A 2004, Part 3 Ch. 3):
//   eps_p = eps0 exp(-(rho / N)^beta),   p = {eps0, rho, beta}
// eps0 the limiting permanent strain (N -> infinity), rho > 0 a scale in cycles, beta > 0 a shape
// exponent. The MEPDG writes the layer rut as delta_a = beta1 (eps0 / eps_r) exp(-(rho/N)^beta)
// eps_v h with eps_r the resilient strain of the lab test; eps0 here is the lab curve's
// (eps0 / eps_r) * eps_r. Valid for N >= 1, rho > 0, beta > 0.
template <typename T>
T TsengLytton(const T* p, double n_cycles) {
  using std::exp;
  using std::pow;
  return p[0] * exp(-pow(p[1] / n_cycles, p[2]));
}

// The ratio eps0 / eps_r the MEPDG tabulates, from a fitted eps0 and the resilient strain eps_r
// of the same test. eps_r > 0.
inline double TsengLyttonStrainRatio(double eps0, double eps_r) { return eps0 / eps_r; }

// Combined strain-rate law of the ratcheting regime (paper Eq. 27):
//   dgamma/dN = C (P0/k_n)^a1 (dsigma)^a2 (mu)^a3 (k_t/k_n)^a4,   p = {C, a1, a2, a3, a4}
// The paper's exponents: a1 = 1 (Eq. 21), a2 = 3 (Fig. 9b), a3 = -2 (Eq. 22), a4 = -0.3 (Eq. 23;
// Eq. 27 writes (k_n/k_t)^0.3). All arguments dimensionless: P0/k_n the pressure in units of the
// 2D contact stiffness, dsigma the deviatoric amplitude in units of P0.
// Valid in the ratcheting regime only: the paper's ranges are 1e-4 <= P0/k_n <= 1e-2,
// dsigma up to about 0.3, mu above the ratcheting onset (0.05 in Fig. 10) up to about 1,
// 1e-3 <= k_t/k_n <= 1. Below the onset (shakedown) the rate is zero, not a power law.
template <typename T>
T StrainRateCombined(const T* p, double p0_over_kn, double dsigma, double mu, double kt_over_kn) {
  using std::pow;
  return p[0] * pow(T(p0_over_kn), p[1]) * pow(T(dsigma), p[2]) * pow(T(mu), p[3]) *
         pow(T(kt_over_kn), p[4]);
}

// One factor of Eq. 27 with the others held fixed (paper Eqs. 21, 22, 23 and Fig. 9b):
//   dgamma/dN = C x^a,   p = {C, a}
// x = P0/k_n (Eq. 21, a = 1), dsigma (Fig. 9b, a = 3), mu (Eq. 22, a = -2.0 +- 0.05) or
// k_t/k_n (Eq. 23, a = -0.3). C absorbs the fixed factors. Valid for x > 0 in the ratcheting
// regime (see StrainRateCombined).
template <typename T>
T StrainRatePower(const T* p, double x) {
  using std::pow;
  return p[0] * pow(T(x), p[1]);
}

// --- Shakedown ranges -----------------------------------------------------------------------
//
// Werkmeister, Dawson & Wellner (2001; Werkmeister 2003 thesis), adopted in EN 13286-7:2004
// Annex C, classify a multi-stage repeated-load test by the permanent (axial) strain accumulated
// between load cycles 3000 and 5000:
//   range A (plastic shakedown):     eps_p(5000) - eps_p(3000) < 4.5e-5   (0.045e-3)
//   range B (plastic creep):         4.5e-5 <= difference <= 4.0e-4       (0.4e-3)
//   range C (incremental collapse):  difference > 4.0e-4
// THESE THRESHOLDS ARE FROM SECONDARY SOURCES (docs/design.md §5) and must be checked against the text of
// EN 13286-7 / Werkmeister 2001 before a result is relied on; they are parameters here for that
// reason. Valid for a test of at least 5000 cycles at one stress state.

enum class ShakedownRange { kA, kB, kC };

inline constexpr std::string_view ToString(ShakedownRange r) {
  switch (r) {
    case ShakedownRange::kA: return "A";
    case ShakedownRange::kB: return "B";
    case ShakedownRange::kC: return "C";
  }
  return "?";
}

inline std::optional<ShakedownRange> ParseShakedownRange(std::string_view s) {
  if (s == "A") return ShakedownRange::kA;
  if (s == "B") return ShakedownRange::kB;
  if (s == "C") return ShakedownRange::kC;
  return std::nullopt;
}

// One-line meaning for reports.
inline constexpr std::string_view Describe(ShakedownRange r) {
  switch (r) {
    case ShakedownRange::kA: return "plastic shakedown (strain rate decays to zero)";
    case ShakedownRange::kB: return "plastic creep (intermediate, steady small rate)";
    case ShakedownRange::kC: return "incremental collapse (rate does not decay)";
  }
  return "?";
}

struct ShakedownCriteria {
  double first_cycle = 3000.0;  // N at which the first strain is read
  double last_cycle = 5000.0;   // N at which the second strain is read
  double a_b_limit = 4.5e-5;    // difference below this: range A
  double b_c_limit = 4.0e-4;    // difference above this: range C
};

// Range from eps_p(first_cycle) and eps_p(last_cycle) (dimensionless strains). Both limits
// belong to range B ("4.5e-5 to 4e-4"). A negative difference (strain recovered) is range A.
inline ShakedownRange ClassifyShakedown(double eps_p_first,
                                        double eps_p_last,
                                        const ShakedownCriteria& c = {}) {
  const double d = eps_p_last - eps_p_first;
  if (d < c.a_b_limit) return ShakedownRange::kA;
  if (d <= c.b_c_limit) return ShakedownRange::kB;
  return ShakedownRange::kC;
}

}  // namespace models
