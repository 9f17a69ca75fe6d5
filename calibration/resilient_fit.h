// Fitting resilient-modulus models (models/resilient.h) to a table of stress states and moduli,
// with the identifiability guard of docs/design.md §5.
//
//   std::vector<calib::ResilientPoint> pts = {calib::TriaxialPoint(20.7, 62.1, 142e3), ...};
//   calib::ResilientFitResult r = calib::FitResilientModel(
//       calib::ResilientModel::kMepdg, pts, models::kAtmosphericPressureKPa, {});
//   if (r.fit.accepted) use(r.fit.Value("k1"), r.fit.StandardError("k1"));
//
// Models and parameter names (eta / p_a = normalising_stress, same unit as the stresses):
//   k-theta       M_R = k (theta/eta)^n                                   {k, n}      (Eq. 24)
//   uzan          M_R = k (theta/eta)^n (sigma_d/eta)^m                   {k, n, m}   (Eq. 26)
//   uzan-equal    M_R = k (theta sigma_d / eta^2)^n                       {k, n}      (Eq. 26, m = n)
//   mepdg         M_R = k1 p_a (theta/p_a)^k2 (tau_oct/p_a + 1)^k3        {k1, k2, k3}
//   nchrp-1-28a   M_R = k1 p_a ((theta - 3k6)/p_a)^k2 (tau_oct/p_a + k7)^k3 {k1, k2, k3, k6, k7}
//   witczak-uzan  M_R = k1 p_a (theta/p_a)^k2 (tau_oct/p_a)^k3            {k1, k2, k3}
// k and k1 carry the unit of M_R for k-theta/uzan; k1 is dimensionless for the p_a forms.
//
// Start values come from linear least squares in log space (exact for every model but
// NCHRP 1-28A, whose k6 = 0, k7 = 1 start makes it the MEPDG model). NCHRP 1-28A keeps its
// defining bounds k6 <= 0, k7 >= 1 (Andrei et al. 2004); no other coefficient is constrained
// (k2 >= 0, k3 <= 0 are typical, not laws: docs/design.md §5).
//
// Identifiability guard (refused, or with options.fit.force a warning in fit.warnings):
//   - fewer points than free parameters + 1;
//   - a model with both a theta and a sigma_d / tau_oct term fitted to a single confining stress
//     (theta and sigma_d then move together: k2 and k3 cannot be separated);
//   - |correlation| > max_predictor_correlation between the log-predictors
//     (ln theta, ln sigma_d or ln(tau_oct/p_a + 1));
//   - a predictor that does not vary at all;
//   - an ill-conditioned Jacobian (CurveFitOptions::max_condition_number).
// Invalid data (a non-finite value, M_R <= 0, theta <= 0, sigma_d < 0) is refused even with force.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calibration/curve_fit.h"
#include "calibration/residual_space.h"
#include "models/catalog.h"

namespace calib {

// One measured state. All stresses and M_R in one unit (kPa, MPa, psi, or units of P0).
struct ResilientPoint {
  double sigma3 = 0.0;   // confining stress
  double sigma_d = 0.0;  // (peak cyclic) deviator stress
  double theta = 0.0;    // bulk stress; triaxial: sigma_d + 3 sigma3
  double tau_oct = 0.0;  // octahedral shear stress; triaxial: (sqrt 2 / 3) sigma_d
  double M_R = 0.0;      // resilient modulus
};

// A triaxial point: theta and tau_oct from sigma3 and sigma_d (models/resilient.h).
ResilientPoint TriaxialPoint(double sigma3, double sigma_d, double m_r);

// The models and their names: the catalogue's enum (models/catalog.h), one string table for the
// calibration library, the material file, the exports and the CLI: "k-theta", "uzan",
// "uzan-equal", "mepdg", "nchrp-1-28a", "witczak-uzan".
using models::ResilientModel;
using models::ResilientModelFromString;
using models::ToString;
const std::vector<ResilientModel>& AllResilientModels();
// Coefficient names in parameter-block order: the catalogue form's (see the table above).
std::vector<std::string> ResilientParameterNames(ResilientModel m);
// The catalogue form's normalising stress: "eta" for k-theta and Uzan (paper notation), "pa"
// for the MEPDG family.
std::string NormalisingStressName(ResilientModel m);

// The model's M_R at a point, with coefficients p in ResilientParameterNames order.
double PredictResilientModulus(ResilientModel m,
                               const std::vector<double>& p,
                               const ResilientPoint& point,
                               double normalising_stress);

struct ResilientFitOptions {
  ResidualSpace space = ResidualSpace::kLog;
  double max_predictor_correlation = 0.985;
  CurveFitOptions fit;  // loss, fixed parameters, bounds (override the model's), force, solver
};

struct ResilientFitResult {
  ResilientModel model = ResilientModel::kKTheta;
  double normalising_stress = 0.0;  // eta or p_a, in the unit of the stresses
  CurveFitResult fit;               // named parameters, stderr, r2, N, space, warnings
};

ResilientFitResult FitResilientModel(ResilientModel model,
                                     const std::vector<ResilientPoint>& points,
                                     double normalising_stress,
                                     const ResilientFitOptions& options);

}  // namespace calib
