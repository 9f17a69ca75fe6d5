#include "calibration/polynomial_fit.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "calibration/linear_least_squares.h"
#include "models/resilient.h"

namespace calib {

namespace {

struct QuadraticResidual {
  QuadraticResidual(double x, double y, ResidualSpace space) : x_(x), y_(y), space_(space) {}
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    return SpaceResidual(space_, y_, models::Quadratic(p, x_), r);
  }
  double x_, y_;
  ResidualSpace space_;
};

CurveFitResult Refused(int n, ResidualSpace space, const std::string& reason) {
  return RefusedFit({"a", "b", "c"}, n, space, reason);
}

}  // namespace

CurveFitResult FitQuadratic(const std::vector<double>& x,
                            const std::vector<double>& y,
                            const PolynomialFitOptions& options) {
  const int n = static_cast<int>(x.size());
  if (x.size() != y.size()) return Refused(n, options.space, "x and y differ in length");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      return Refused(n, options.space, "point " + std::to_string(i + 1) + ": non-finite value");
    }
    if (options.space == ResidualSpace::kLog && !(y[i] > 0.0)) {
      return Refused(n,
                     options.space,
                     "point " + std::to_string(i + 1) + ": log space needs y > 0");
    }
  }
  const std::set<double> distinct(x.begin(), x.end());
  if (distinct.size() < 3) {
    return Refused(n,
                   options.space,
                   "too few distinct x values: " + std::to_string(distinct.size()) +
                       " (a quadratic needs at least 3)");
  }
  // Exact linear least squares as the start: the linear-space fit converges in one step.
  std::vector<double> x2(x.size());
  std::transform(x.begin(), x.end(), x2.begin(), [](double v) { return v * v; });
  std::vector<double> start = LinearLeastSquaresWithIntercept({x, x2}, y);
  CurveFitProblem problem({"a", "b", "c"}, start);
  problem.set_residual_space(options.space);
  for (int i = 0; i < n; ++i) {
    problem.AddObservation(new ceres::AutoDiffCostFunction<QuadraticResidual, 1, 3>(
                               new QuadraticResidual(x[i], y[i], options.space)),
                           InSpace(options.space, y[i]));
  }
  return problem.Solve(options.fit);
}

}  // namespace calib
