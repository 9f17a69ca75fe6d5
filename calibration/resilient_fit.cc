#include "calibration/resilient_fit.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "calibration/linear_least_squares.h"
#include "calibration/predictor_check.h"
#include "models/catalog.h"
#include "models/numbers.h"
#include "models/resilient.h"

namespace calib {

namespace {

using models::kNaN;

// The catalogue form's normalising stress ("eta" or "pa").
std::string Normaliser(ResilientModel m) {
  return std::string(models::ResilientForm(m).constants.front());
}

// The model equation of models/resilient.h, dispatched at run time. N is the size of the
// parameter block, so that a 2-parameter instantiation never indexes p[2] (dead code or not).
template <int N, typename T>
bool Evaluate(ResilientModel m, const T* p, const ResilientPoint& s, double eta, T* mr) {
  if constexpr (N == 2) {
    if (m == ResilientModel::kKTheta) {
      *mr = models::KTheta(p, s.theta, eta);
      return true;
    }
    if (m == ResilientModel::kUzanEqual) {
      *mr = models::UzanEqualExponents(p, s.theta, s.sigma_d, eta);
      return true;
    }
  } else if constexpr (N == 3) {
    if (m == ResilientModel::kUzan) {
      *mr = models::Uzan(p, s.theta, s.sigma_d, eta);
      return true;
    }
    if (m == ResilientModel::kMepdg) {
      *mr = models::Mepdg(p, s.theta, s.tau_oct, eta);
      return true;
    }
    if (m == ResilientModel::kWitczakUzan) {
      *mr = models::WitczakUzan(p, s.theta, s.tau_oct, eta);
      return true;
    }
  } else if constexpr (N == 5) {
    if (m == ResilientModel::kNchrp128a) {
      // Outside theta - 3 k6 > 0 and tau_oct/p_a + k7 > 0 the powers are undefined: report a
      // failed evaluation so that Ceres rejects the step (ceres/cost_function.h).
      if (!(T(s.theta) - 3.0 * p[3] > T(0.0)) || !(T(s.tau_oct / eta) + p[4] > T(0.0))) {
        return false;
      }
      *mr = models::Nchrp128a(p, s.theta, s.tau_oct, eta);
      return true;
    }
  }
  return false;
}

// (observed - model) in the chosen space; unit weights (noise level estimated from the fit).
template <int N>
struct ResilientResidual {
  ResilientResidual(ResilientModel model, ResilientPoint point, double eta, ResidualSpace space)
      : model_(model), point_(point), eta_(eta), space_(space) {}

  template <typename T>
  bool operator()(const T* const p, T* residual) const {
    T mr;
    if (!Evaluate<N>(model_, p, point_, eta_, &mr)) return false;
    return SpaceResidual(space_, point_.M_R, mr, residual);
  }

 private:
  ResilientModel model_;
  ResilientPoint point_;
  double eta_;
  ResidualSpace space_;
};

ceres::CostFunction* MakeCost(ResilientModel m,
                              const ResilientPoint& s,
                              double eta,
                              ResidualSpace space) {
  switch (models::ResilientForm(m).coefficients.size()) {
    case 2:
      return new ceres::AutoDiffCostFunction<ResilientResidual<2>, 1, 2>(
          new ResilientResidual<2>(m, s, eta, space));
    case 3:
      return new ceres::AutoDiffCostFunction<ResilientResidual<3>, 1, 3>(
          new ResilientResidual<3>(m, s, eta, space));
    default:
      return new ceres::AutoDiffCostFunction<ResilientResidual<5>, 1, 5>(
          new ResilientResidual<5>(m, s, eta, space));
  }
}

// The log-predictors of each model (columns of the log-linear form), with their names.
struct Predictors {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
};

Predictors LogPredictors(ResilientModel m, const std::vector<ResilientPoint>& pts, double eta) {
  Predictors out;
  auto add = [&](const std::string& name, auto f) {
    std::vector<double> c;
    for (const ResilientPoint& s : pts) c.push_back(f(s));
    out.names.push_back(name);
    out.columns.push_back(std::move(c));
  };
  auto ln_theta = [&](const ResilientPoint& s) { return std::log(s.theta / eta); };
  switch (m) {
    case ResilientModel::kKTheta: add("ln(theta)", ln_theta); break;
    case ResilientModel::kUzan:
      add("ln(theta)", ln_theta);
      add("ln(sigma_d)", [&](const ResilientPoint& s) { return std::log(s.sigma_d / eta); });
      break;
    case ResilientModel::kUzanEqual:
      add("ln(theta sigma_d)",
          [&](const ResilientPoint& s) { return std::log(s.theta * s.sigma_d / (eta * eta)); });
      break;
    case ResilientModel::kMepdg:
    case ResilientModel::kNchrp128a:
      add("ln(theta)", ln_theta);
      add("ln(tau_oct/pa + 1)",
          [&](const ResilientPoint& s) { return std::log(s.tau_oct / eta + 1.0); });
      break;
    case ResilientModel::kWitczakUzan:
      add("ln(theta)", ln_theta);
      add("ln(tau_oct)", [&](const ResilientPoint& s) { return std::log(s.tau_oct / eta); });
      break;
  }
  return out;
}

// Start values: least squares of ln M_R on the log-predictors (minimum-norm when collinear, so a
// forced fit still starts somewhere sensible).
std::vector<double> StartValues(ResilientModel m,
                                const std::vector<ResilientPoint>& pts,
                                double eta,
                                const Predictors& pred) {
  std::vector<double> ln_mr;
  for (const ResilientPoint& s : pts) ln_mr.push_back(std::log(s.M_R));
  std::vector<double> p = LinearLeastSquaresWithIntercept(pred.columns, ln_mr);
  p[0] = std::exp(p[0]);
  if (Normaliser(m) == "pa") p[0] /= eta;  // k1 p_a = exp(b0)
  if (m == ResilientModel::kNchrp128a) {
    p.push_back(0.0);  // k6
    p.push_back(1.0);  // k7: the MEPDG model
  }
  return p;
}

bool UsesShearTerm(ResilientModel m) {
  return m == ResilientModel::kUzan || m == ResilientModel::kMepdg ||
         m == ResilientModel::kNchrp128a || m == ResilientModel::kWitczakUzan;
}

bool NeedsPositiveShear(ResilientModel m) {
  return m == ResilientModel::kUzan || m == ResilientModel::kUzanEqual ||
         m == ResilientModel::kWitczakUzan;
}

// Data the model cannot be evaluated on: refused even with force.
std::string InvalidData(ResilientModel m, const std::vector<ResilientPoint>& pts, double eta) {
  if (!(eta > 0.0) || !std::isfinite(eta)) {
    return Normaliser(m) + " must be > 0, got " + models::FormatSignificant(eta);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const ResilientPoint& s = pts[i];
    const std::string at = "point " + std::to_string(i + 1) + ": ";
    for (double v : {s.sigma3, s.sigma_d, s.theta, s.tau_oct, s.M_R}) {
      if (!std::isfinite(v)) return at + "non-finite value";
    }
    if (!(s.M_R > 0.0)) return at + "M_R must be > 0, got " + models::FormatSignificant(s.M_R);
    if (!(s.theta > 0.0))
      return at + "theta must be > 0, got " + models::FormatSignificant(s.theta);
    if (s.sigma3 < 0.0)
      return at + "sigma3 must be >= 0, got " + models::FormatSignificant(s.sigma3);
    if (s.sigma_d < 0.0)
      return at + "sigma_d must be >= 0, got " + models::FormatSignificant(s.sigma_d);
    if (s.tau_oct < 0.0)
      return at + "tau_oct must be >= 0, got " + models::FormatSignificant(s.tau_oct);
    if (NeedsPositiveShear(m) && !(s.sigma_d > 0.0 && s.tau_oct > 0.0)) {
      return at + std::string(ToString(m)) + " needs sigma_d > 0 and tau_oct > 0";
    }
  }
  return "";
}

}  // namespace

ResilientPoint TriaxialPoint(double sigma3, double sigma_d, double m_r) {
  ResilientPoint p;
  p.sigma3 = sigma3;
  p.sigma_d = sigma_d;
  p.theta = models::BulkStressTriaxial(sigma3, sigma_d);
  p.tau_oct = models::OctahedralShearTriaxial(sigma_d);
  p.M_R = m_r;
  return p;
}

const std::vector<ResilientModel>& AllResilientModels() {
  static const std::vector<ResilientModel> all = [] {
    std::vector<ResilientModel> v;
    for (const models::ResilientModelName& n : models::ResilientModelNames()) v.push_back(n.model);
    return v;
  }();
  return all;
}

std::vector<std::string> ResilientParameterNames(ResilientModel m) {
  std::vector<std::string> names;
  for (const models::CoefficientInfo& c : models::ResilientForm(m).coefficients) {
    names.emplace_back(c.name);
  }
  return names;
}

std::string NormalisingStressName(ResilientModel m) { return Normaliser(m); }

double PredictResilientModulus(ResilientModel m,
                               const std::vector<double>& p,
                               const ResilientPoint& point,
                               double normalising_stress) {
  double mr = kNaN;
  bool ok = false;
  switch (p.size()) {
    case 2: ok = Evaluate<2>(m, p.data(), point, normalising_stress, &mr); break;
    case 3: ok = Evaluate<3>(m, p.data(), point, normalising_stress, &mr); break;
    case 5: ok = Evaluate<5>(m, p.data(), point, normalising_stress, &mr); break;
    default: break;
  }
  return ok && p.size() == models::ResilientForm(m).coefficients.size() ? mr : kNaN;
}

ResilientFitResult FitResilientModel(ResilientModel model,
                                     const std::vector<ResilientPoint>& points,
                                     double normalising_stress,
                                     const ResilientFitOptions& options) {
  ResilientFitResult out;
  out.model = model;
  out.normalising_stress = normalising_stress;
  const std::vector<std::string> names = ResilientParameterNames(model);
  const int p = static_cast<int>(names.size());

  auto refused_early = [&](const std::string& reason) {
    out.fit = RefusedFit(names, static_cast<int>(points.size()), options.space, reason);
    return out;
  };

  const std::string invalid = InvalidData(model, points, normalising_stress);
  if (!invalid.empty()) return refused_early(std::string(ToString(model)) + ": " + invalid);
  const int p_free = p - static_cast<int>(options.fit.fixed_parameters.size());
  if (static_cast<int>(points.size()) <= p_free) {
    return refused_early("too few points: " + std::to_string(points.size()) + " observations for " +
                         std::to_string(p_free) + " free parameters of " +
                         std::string(ToString(model)) + " (need at least " +
                         std::to_string(p_free + 1) + ")");
  }

  // Model-level identifiability checks (refusals that --force turns into warnings).
  std::vector<std::string> reasons;
  const Predictors pred = LogPredictors(model, points, normalising_stress);
  if (UsesShearTerm(model)) {
    std::vector<double> s3;
    for (const ResilientPoint& s : points) s3.push_back(s.sigma3);
    if (!Varies(s3)) {
      reasons.push_back("collinear predictors: a single confining stress (sigma3 = " +
                        models::FormatSignificant(s3.front()) +
                        ") cannot separate the theta and the " +
                        (model == ResilientModel::kUzan ? "sigma_d" : "tau_oct") + " terms of " +
                        std::string(ToString(model)) + "; test at several confining stresses");
    }
  }
  for (std::string r : CollinearityProblems(pred.names, pred.columns,
                                            options.max_predictor_correlation)) {
    reasons.push_back(std::move(r));
  }
  if (!reasons.empty() && !options.fit.force) {
    ResilientFitResult r = refused_early(reasons.front());
    for (std::size_t i = 1; i < reasons.size(); ++i) r.fit.warnings.push_back(reasons[i]);
    return r;
  }

  CurveFitProblem problem(names, StartValues(model, points, normalising_stress, pred));
  problem.set_residual_space(options.space);
  for (const ResilientPoint& s : points) {
    problem.AddObservation(MakeCost(model, s, normalising_stress, options.space),
                           InSpace(options.space, s.M_R));
  }
  CurveFitOptions fit_options = options.fit;
  if (model == ResilientModel::kNchrp128a && fit_options.lower_bounds.empty() &&
      fit_options.upper_bounds.empty()) {
    // Defining constraints of the harmonized model (Andrei et al. 2004): k6 <= 0, k7 >= 1.
    fit_options.lower_bounds.assign(p, std::nullopt);
    fit_options.upper_bounds.assign(p, std::nullopt);
    fit_options.upper_bounds[3] = 0.0;
    fit_options.lower_bounds[4] = 1.0;
  }
  out.fit = problem.Solve(fit_options);
  for (const std::string& r : reasons) Refuse(r, options.fit.force, &out.fit);
  return out;
}

}  // namespace calib
