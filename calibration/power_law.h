// Multiplicative power laws y = C prod_i x_i^(a_i), the form of the paper's strain-rate laws:
//   d gamma / dN  ~  P0/k_n                                         (Eq. 21)
//                 ~  dsigma^3                                       (Fig. 9b)
//                 ~  mu^-2                                          (Eq. 22)
//                 ~  (k_t/k_n)^-0.3                                 (Eq. 23)
// and combined (Eq. 27)
//   d gamma / dN = C (P0/k_n)^a1 dsigma^a2 mu^a3 (k_t/k_n)^a4,
// printed with a1 = 1, a2 = 3, a3 = -2, a4 = -0.3 (k_n/k_t)^0.3; here every exponent is free.
//
// In log space (the default) ln y = ln C + sum a_i ln x_i is linear, so the fit is exact linear
// least squares in (ln C, a_i) and the start values are already the solution; C itself is the
// fitted parameter, so its standard error is that of C (delta method through Ceres' Jacobian).
// Parameter names: "C", then "exp_<predictor name>" (models/catalog.h: exp_p0, exp_dsigma,
// exp_mu, exp_kt for the strain-rate law).
//
// Guard: y > 0 and x_i > 0 (refused even with force); a predictor that does not vary, or
// |correlation| of two ln x_i above max_predictor_correlation, is refused (force: warning).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "calibration/curve_fit.h"
#include "calibration/residual_space.h"

namespace calib {

// One predictor column (all > 0), its name in coefficient names ("p0" -> "exp_p0") and, for
// messages, what it is ("P0/k_n"; the name when empty).
struct PowerLawPredictor {
  std::string name;
  std::vector<double> values;
  std::string label;
};

struct PowerLawFitOptions {
  ResidualSpace space = ResidualSpace::kLog;
  double max_predictor_correlation = 0.985;
  CurveFitOptions fit;
};

// The law's value for coefficients p = {C, a_1, ..., a_K} at predictors x[0..K-1]. With the four
// factors of Eq. 27 in order it is models::StrainRateCombined (models/permanent.h), with one it is
// models::StrainRatePower; the variable length lets a fit leave out factors that do not vary.
template <typename T>
T PowerLaw(const T* p, const double* x, int num_predictors) {
  using std::pow;
  T y = p[0];
  for (int i = 0; i < num_predictors; ++i) y *= pow(T(x[i]), p[i + 1]);
  return y;
}

// At most 4 predictors (the combined law).
CurveFitResult FitPowerLaw(const std::vector<PowerLawPredictor>& predictors,
                           const std::vector<double>& y,
                           const PowerLawFitOptions& options);

// Eq. 27 over runs: the predictors that vary across the runs get a free exponent; a predictor
// that is the same in every run cannot be separated from C, so it is left out of the law and a
// note saying so ("mu = 0.1 in every run: its exponent is not fitted and is absorbed into C") is
// added to the result's warnings. Refused when no predictor varies. Predictor names: p0 (P0/k_n),
// dsigma, mu, kt (k_t/k_n).
struct StrainRatePoint {
  double P0_over_kn = 0.0;  // confining pressure over normal stiffness [-]
  double dsigma = 0.0;      // deviator amplitude, units of P0 [-]
  double mu = 0.0;          // friction coefficient [-]
  double kt_over_kn = 0.0;  // stiffness ratio [-]
  double rate = 0.0;        // d gamma / dN in the ratcheting regime [-/cycle]
};

CurveFitResult FitStrainRateLaw(const std::vector<StrainRatePoint>& points,
                                const PowerLawFitOptions& options);

}  // namespace calib
