// Nonlinear least-squares curve fitting on Ceres, with the statistics a calibration must report.
//
//   calib::CurveFitProblem problem({"k", "n"}, {1.0, 0.5});         // names and start values
//   for (const auto& obs : data)
//     problem.AddObservation(
//         new ceres::AutoDiffCostFunction<MyResidual, 1, 2>(new MyResidual(obs)), obs.y);
//   calib::CurveFitResult r = problem.Solve(options);
//   if (!r.accepted) ... r.refusal ...
//
// One parameter block of p parameters; every observation contributes one residual
//   r_i = (y_i - f(x_i; p)) / sigma_i
// computed by its cost function (the functor owns the residual space: log or linear). The problem
// takes ownership of the cost functions.
//
// Background (after ceres/covariance.h). At the minimum x* of 1/2 sum r_i^2 the covariance of the
// estimate is
//   C(x*) = s^2 inverse[J'(x*) J(x*)],
// J the Jacobian of the residuals. When the residuals are scaled by known standard deviations
// (CurveFitOptions::noise_known) s^2 = 1. When they are not (the usual curve fit: sigma_i = 1 and
// the noise level unknown), s^2 is estimated from the residuals:
//   s^2 = 2 * final_cost / (N - p_free)      (Ceres' cost is 1/2 sum r^2)
// and C is Ceres' inverse[J'J] scaled by it. This reproduces the standard deviations the NIST
// StRD certify (tests/calibration/nist_test.cc).
//
// WARNING. inverse[J'J] is meaningless when J is rank deficient or nearly so: two parameters that
// the data cannot tell apart (k2 and k3 of the MEPDG model from a single confining stress) give a
// huge, unstable covariance and estimates that are one arbitrary point of a valley. The fit
// therefore computes the condition number of J with its columns scaled to unit length (so that
// parameter units do not matter) from a dense SVD and refuses the fit when it exceeds
// CurveFitOptions::max_condition_number, or when N <= p_free. With `force` the numbers are
// returned anyway, with the reason in `warnings`. Model-specific guards (collinear predictors)
// live with the models (resilient_fit.h) and use the same accept/refuse/force mechanism.
#pragma once

#include <ceres/ceres.h>

#include <optional>
#include <string>
#include <vector>

#include "calibration/residual_space.h"

namespace calib {

// Robust loss applied to each residual (Ceres LossFunction), scale in residual units.
enum class LossType { kNone, kHuber, kCauchy };
std::optional<LossType> LossTypeFromString(const std::string& s);  // "none", "huber", "cauchy"
std::string ToString(LossType t);

struct CurveFitOptions {
  LossType loss = LossType::kNone;
  double loss_scale = 1.0;  // a in Huber/Cauchy, in units of the residual

  // Per-parameter bounds (empty, or one entry per parameter; nullopt = unbounded).
  std::vector<std::optional<double>> lower_bounds;
  std::vector<std::optional<double>> upper_bounds;
  // Indices of parameters held at their start value.
  std::vector<int> fixed_parameters;

  // True when the cost functions divide by the known standard deviation of each observation:
  // the covariance is then inverse[J'J], unscaled.
  bool noise_known = false;

  // Identifiability guard: refuse when cond(J with unit columns) exceeds this (see header).
  double max_condition_number = 1e8;
  // Return the numbers of a fit the guard refuses, with the reason in `warnings`.
  bool force = false;

  // Passed through to Ceres. The defaults here are tighter than Ceres' because certified results
  // are checked to many digits: DENSE_QR, tolerances 1e-15, 1000 iterations, silent.
  ceres::Solver::Options solver = DefaultSolverOptions();

  static ceres::Solver::Options DefaultSolverOptions();
  // Ceres-style validation: false and a message naming the field, the value and the constraint.
  bool IsValid(int num_parameters, std::string* error) const;
};

struct CurveFitResult {
  std::vector<std::string> parameter_names;
  std::vector<double> parameters;
  std::vector<double> covariance;       // p x p, row-major, already scaled by s^2 when needed
  std::vector<double> standard_errors;  // sqrt(diag(covariance)); NaN if unavailable
  std::vector<bool> fixed;              // parameters held constant (stderr 0)
  double residual_variance = 0.0;       // s^2 = 2 * final_cost / (N - p_free)
  double r2 = 0.0;                      // 1 - SS_res / SS_tot, in the residual space
  double condition_number = 0.0;        // of J with unit-length columns (free parameters)
  int num_residuals = 0;                // N
  int num_parameters = 0;               // p (all, fixed included)
  int num_free_parameters = 0;          // p_free
  ResidualSpace residual_space = ResidualSpace::kLinear;  // recorded by the caller's functors
  bool covariance_available = false;
  bool accepted = false;     // false: refused (see `refusal`), or the solver failed
  std::string refusal;       // why the fit was refused; empty when accepted
  std::vector<std::string> warnings;  // forced refusals, parameters at bounds, covariance issues
  ceres::Solver::Summary summary;

  // The parameter called `name`; throws std::out_of_range if there is none.
  double Value(const std::string& name) const;
  double StandardError(const std::string& name) const;
  // One line for logs, like Summary::BriefReport().
  std::string BriefReport() const;
};

class CurveFitProblem {
 public:
  CurveFitProblem(std::vector<std::string> parameter_names, std::vector<double> start);
  ~CurveFitProblem();
  CurveFitProblem(const CurveFitProblem&) = delete;
  CurveFitProblem& operator=(const CurveFitProblem&) = delete;

  // One residual r = (observed - model) / sigma from a cost function over the single parameter
  // block (size p). `observed` (in the residual space, e.g. log M_R) and `weight` = 1/sigma^2
  // are used only for R^2. Takes ownership of `cost`.
  void AddObservation(ceres::CostFunction* cost, double observed, double weight = 1.0);

  void set_residual_space(ResidualSpace s) { residual_space_ = s; }
  int num_observations() const { return static_cast<int>(observed_.size()); }

  // Solves from the start values. The problem can be solved again with other options; each
  // Solve starts from the start values given to the constructor.
  CurveFitResult Solve(const CurveFitOptions& options) const;

 private:
  std::vector<std::string> names_;
  std::vector<double> start_;
  std::vector<ceres::CostFunction*> costs_;  // owned
  std::vector<double> observed_;
  std::vector<double> weights_;
  ResidualSpace residual_space_ = ResidualSpace::kLinear;
};

// A result that carries no numbers (NaN parameters, errors, R^2), refused for `reason`: for
// checks made before any solve (invalid data, too few points, collinear predictors).
CurveFitResult RefusedFit(const std::vector<std::string>& parameter_names,
                          int num_residuals,
                          ResidualSpace space,
                          const std::string& reason,
                          std::vector<std::string> warnings = {});

// The refusal rule, for the built-in guard and the model-level ones: without `force` the fit is
// marked refused (accepted = false, `refusal` = reason; the first reason is kept); with `force`
// the reason is appended to `warnings` ("forced: <reason>") and acceptance is unchanged.
void Refuse(const std::string& reason, bool force, CurveFitResult* result);

}  // namespace calib
