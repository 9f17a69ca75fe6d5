#include "calibration/power_law.h"

#include <array>
#include <cmath>
#include <sstream>

#include "calibration/linear_least_squares.h"
#include "calibration/predictor_check.h"
#include "models/numbers.h"

namespace calib {

namespace {

constexpr int kMaxPredictors = 4;

template <int K>
struct PowerLawResidual {
  PowerLawResidual(std::array<double, K> x, double y, ResidualSpace space)
      : x_(x), y_(y), space_(space) {}
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    return SpaceResidual(space_, y_, PowerLaw(p, x_.data(), K), r);
  }
  std::array<double, K> x_;
  double y_;
  ResidualSpace space_;
};

template <int K>
ceres::CostFunction* MakeCost(const std::vector<PowerLawPredictor>& pred,
                              std::size_t i,
                              double y,
                              ResidualSpace space) {
  std::array<double, K> x{};
  for (int k = 0; k < K; ++k) x[k] = pred[k].values[i];
  return new ceres::AutoDiffCostFunction<PowerLawResidual<K>, 1, K + 1>(
      new PowerLawResidual<K>(x, y, space));
}

std::vector<std::string> Names(const std::vector<PowerLawPredictor>& predictors) {
  std::vector<std::string> names = {"C"};
  for (const PowerLawPredictor& p : predictors) names.push_back("exp_" + p.name);
  return names;
}

CurveFitResult Refused(const std::vector<PowerLawPredictor>& predictors,
                       int n,
                       ResidualSpace space,
                       const std::string& reason,
                       std::vector<std::string> warnings = {}) {
  return RefusedFit(Names(predictors), n, space, reason, std::move(warnings));
}

std::string Label(const PowerLawPredictor& p) { return p.label.empty() ? p.name : p.label; }

}  // namespace

CurveFitResult FitPowerLaw(const std::vector<PowerLawPredictor>& predictors,
                           const std::vector<double>& y,
                           const PowerLawFitOptions& options) {
  const int n = static_cast<int>(y.size());
  const int k = static_cast<int>(predictors.size());
  if (k < 1 || k > kMaxPredictors) {
    return Refused(predictors, n, options.space, "a power law needs 1 to 4 predictors");
  }
  for (const PowerLawPredictor& p : predictors) {
    if (static_cast<int>(p.values.size()) != n) {
      return Refused(predictors, n, options.space, "predictor " + p.name + " has the wrong length");
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::string at = "point " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(y[i]) || !(y[i] > 0.0)) {
      return Refused(predictors, n, options.space, at + "the response must be > 0, got " + models::FormatSignificant(y[i]));
    }
    for (const PowerLawPredictor& p : predictors) {
      if (!std::isfinite(p.values[i]) || !(p.values[i] > 0.0)) {
        return Refused(predictors,
                       n,
                       options.space,
                       at + Label(p) + " must be > 0, got " + models::FormatSignificant(p.values[i]));
      }
    }
  }
  if (n <= k + 1) {
    return Refused(predictors,
                   n,
                   options.space,
                   "too few points: " + std::to_string(n) + " observations for " +
                       std::to_string(k + 1) + " free parameters (need at least " +
                       std::to_string(k + 2) + ")");
  }
  std::vector<std::string> names;
  std::vector<std::vector<double>> logs;
  for (const PowerLawPredictor& p : predictors) {
    names.push_back("ln(" + Label(p) + ")");
    std::vector<double> c;
    for (double v : p.values) c.push_back(std::log(v));
    logs.push_back(std::move(c));
  }
  const std::vector<std::string> reasons =
      CollinearityProblems(names, logs, options.max_predictor_correlation);
  if (!reasons.empty() && !options.fit.force) {
    return Refused(predictors,
                   n,
                   options.space,
                   reasons.front(),
                   std::vector<std::string>(reasons.begin() + 1, reasons.end()));
  }
  std::vector<double> ln_y;
  for (double v : y) ln_y.push_back(std::log(v));
  std::vector<double> start = LinearLeastSquaresWithIntercept(logs, ln_y);
  start[0] = std::exp(start[0]);

  CurveFitProblem problem(Names(predictors), start);
  problem.set_residual_space(options.space);
  for (int i = 0; i < n; ++i) {
    ceres::CostFunction* cost = nullptr;
    switch (k) {
      case 1: cost = MakeCost<1>(predictors, i, y[i], options.space); break;
      case 2: cost = MakeCost<2>(predictors, i, y[i], options.space); break;
      case 3: cost = MakeCost<3>(predictors, i, y[i], options.space); break;
      default: cost = MakeCost<4>(predictors, i, y[i], options.space); break;
    }
    problem.AddObservation(cost, InSpace(options.space, y[i]));
  }
  CurveFitResult r = problem.Solve(options.fit);
  for (const std::string& reason : reasons) Refuse(reason, options.fit.force, &r);
  return r;
}

CurveFitResult FitStrainRateLaw(const std::vector<StrainRatePoint>& points,
                                const PowerLawFitOptions& options) {
  std::vector<PowerLawPredictor> all = {
      {"p0", {}, "P0/k_n"}, {"dsigma", {}, "dsigma"}, {"mu", {}, "mu"}, {"kt", {}, "k_t/k_n"}};
  std::vector<double> rate;
  for (const StrainRatePoint& p : points) {
    all[0].values.push_back(p.P0_over_kn);
    all[1].values.push_back(p.dsigma);
    all[2].values.push_back(p.mu);
    all[3].values.push_back(p.kt_over_kn);
    rate.push_back(p.rate);
  }
  std::vector<PowerLawPredictor> varying;
  std::vector<std::string> notes;
  for (PowerLawPredictor& p : all) {
    if (Varies(p.values)) {
      varying.push_back(std::move(p));
    } else if (!p.values.empty()) {
      notes.push_back(Label(p) + " = " + models::FormatSignificant(p.values.front()) +
                      " in every run: its exponent is not fitted and is absorbed into C");
    }
  }
  if (varying.empty()) {
    return Refused(varying,
                   static_cast<int>(points.size()),
                   options.space,
                   "no predictor of the strain-rate law (P0/k_n, dsigma, mu, k_t/k_n) "
                   "varies across the runs",
                   notes);
  }
  CurveFitResult r = FitPowerLaw(varying, rate, options);
  r.warnings.insert(r.warnings.begin(), notes.begin(), notes.end());
  return r;
}

}  // namespace calib
