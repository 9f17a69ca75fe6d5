#include "calibration/curve_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "models/numbers.h"

namespace calib {

namespace {

using models::kNaN;

ceres::LossFunction* MakeLoss(LossType t, double scale) {
  switch (t) {
    case LossType::kNone: return nullptr;
    case LossType::kHuber: return new ceres::HuberLoss(scale);
    case LossType::kCauchy: return new ceres::CauchyLoss(scale);
  }
  return nullptr;
}

// The Jacobian of the residuals at the solution, dense, free columns only.
Eigen::MatrixXd FreeJacobian(ceres::Problem* problem, const std::vector<bool>& fixed) {
  ceres::Problem::EvaluateOptions eval;
  eval.apply_loss_function = false;
  ceres::CRSMatrix crs;
  problem->Evaluate(eval, nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) full(r, crs.cols[k]) = crs.values[k];
  }
  // A constant block (all parameters fixed) is not in the Jacobian at all; with a SubsetManifold
  // Ceres already returns the Jacobian in the tangent space (free columns only).
  int free = 0;
  for (bool f : fixed) free += f ? 0 : 1;
  if (crs.num_cols == 0) return Eigen::MatrixXd(crs.num_rows, 0);
  if (crs.num_cols == free) return full;
  Eigen::MatrixXd j(crs.num_rows, free);
  int c = 0;
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    if (!fixed[i]) j.col(c++) = full.col(static_cast<int>(i));
  }
  return j;
}

// cond(J D), D scaling every column to unit length: invariant to the units of the parameters.
// Infinite for a zero column (a parameter the residuals do not depend on).
double ScaledConditionNumber(Eigen::MatrixXd j) {
  if (j.cols() == 0) return 1.0;
  for (int c = 0; c < j.cols(); ++c) {
    const double n = j.col(c).norm();
    if (!(n > 0.0) || !std::isfinite(n)) return std::numeric_limits<double>::infinity();
    j.col(c) /= n;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
  const auto& s = svd.singularValues();
  const double smin = s(s.size() - 1);
  if (!(smin > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / smin;
}

}  // namespace

std::optional<LossType> LossTypeFromString(const std::string& s) {
  if (s == "none") return LossType::kNone;
  if (s == "huber") return LossType::kHuber;
  if (s == "cauchy") return LossType::kCauchy;
  return std::nullopt;
}

std::string ToString(LossType t) {
  switch (t) {
    case LossType::kNone: return "none";
    case LossType::kHuber: return "huber";
    case LossType::kCauchy: return "cauchy";
  }
  return "?";
}

std::optional<ResidualSpace> ResidualSpaceFromString(const std::string& s) {
  if (s == "log") return ResidualSpace::kLog;
  if (s == "linear") return ResidualSpace::kLinear;
  return std::nullopt;
}

std::string ToString(ResidualSpace s) { return s == ResidualSpace::kLog ? "log" : "linear"; }

ceres::Solver::Options CurveFitOptions::DefaultSolverOptions() {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = 1000;
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 1e-15;
  o.parameter_tolerance = 1e-15;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

bool CurveFitOptions::IsValid(int num_parameters, std::string* error) const {
  auto fail = [&](const std::string& field, const std::string& value, const std::string& rule) {
    *error = "Invalid configuration. CurveFitOptions::" + field + " = " + value +
             ". Violated constraint: " + rule;
    return false;
  };
  if (!(loss_scale > 0.0)) return fail("loss_scale", models::FormatSignificant(loss_scale), "loss_scale > 0");
  if (!lower_bounds.empty() && static_cast<int>(lower_bounds.size()) != num_parameters) {
    return fail("lower_bounds.size()",
                std::to_string(lower_bounds.size()),
                "empty or one per parameter (" + std::to_string(num_parameters) + ")");
  }
  if (!upper_bounds.empty() && static_cast<int>(upper_bounds.size()) != num_parameters) {
    return fail("upper_bounds.size()",
                std::to_string(upper_bounds.size()),
                "empty or one per parameter (" + std::to_string(num_parameters) + ")");
  }
  for (int i : fixed_parameters) {
    if (i < 0 || i >= num_parameters) {
      return fail("fixed_parameters[]",
                  std::to_string(i),
                  "0 <= index < " + std::to_string(num_parameters));
    }
  }
  if (!(max_condition_number > 1.0)) {
    return fail("max_condition_number", models::FormatSignificant(max_condition_number), "max_condition_number > 1");
  }
  return true;
}

double CurveFitResult::Value(const std::string& name) const {
  for (std::size_t i = 0; i < parameter_names.size(); ++i) {
    if (parameter_names[i] == name) return parameters[i];
  }
  throw std::out_of_range("no fitted parameter named '" + name + "'");
}

double CurveFitResult::StandardError(const std::string& name) const {
  for (std::size_t i = 0; i < parameter_names.size(); ++i) {
    if (parameter_names[i] == name) return standard_errors[i];
  }
  throw std::out_of_range("no fitted parameter named '" + name + "'");
}

std::string CurveFitResult::BriefReport() const {
  std::ostringstream os;
  os << (accepted ? "accepted" : "refused") << ": N=" << num_residuals
     << " p=" << num_free_parameters << " r2=" << models::FormatSignificant(r2) << " s2=" << models::FormatSignificant(residual_variance)
     << " cond=" << models::FormatSignificant(condition_number) << " space=" << ToString(residual_space);
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    os << ' ' << parameter_names[i] << '=' << models::FormatSignificant(parameters[i]) << "+-"
       << models::FormatSignificant(standard_errors[i]);
  }
  if (!refusal.empty()) os << " (" << refusal << ')';
  return os.str();
}

CurveFitResult RefusedFit(const std::vector<std::string>& parameter_names,
                          int num_residuals,
                          ResidualSpace space,
                          const std::string& reason,
                          std::vector<std::string> warnings) {
  CurveFitResult r;
  const std::size_t p = parameter_names.size();
  r.parameter_names = parameter_names;
  r.parameters.assign(p, kNaN);
  r.standard_errors.assign(p, kNaN);
  r.covariance.assign(p * p, kNaN);
  r.fixed.assign(p, false);
  r.num_parameters = static_cast<int>(p);
  r.num_free_parameters = static_cast<int>(p);
  r.num_residuals = num_residuals;
  r.residual_space = space;
  r.r2 = kNaN;
  r.residual_variance = kNaN;
  r.condition_number = kNaN;
  r.accepted = false;
  r.refusal = reason;
  r.warnings = std::move(warnings);
  return r;
}

void Refuse(const std::string& reason, bool force, CurveFitResult* result) {
  if (force) {
    result->warnings.push_back("forced: " + reason);
    return;
  }
  if (result->refusal.empty()) result->refusal = reason;
  result->accepted = false;
}

CurveFitProblem::CurveFitProblem(std::vector<std::string> parameter_names,
                                 std::vector<double> start)
    : names_(std::move(parameter_names)), start_(std::move(start)) {
  if (names_.size() != start_.size()) {
    throw std::invalid_argument("CurveFitProblem: " + std::to_string(names_.size()) +
                                " names but " + std::to_string(start_.size()) + " start values");
  }
}

CurveFitProblem::~CurveFitProblem() {
  for (ceres::CostFunction* c : costs_) delete c;
}

void CurveFitProblem::AddObservation(ceres::CostFunction* cost, double observed, double weight) {
  costs_.push_back(cost);
  observed_.push_back(observed);
  weights_.push_back(weight);
}

CurveFitResult CurveFitProblem::Solve(const CurveFitOptions& options) const {
  const int p = static_cast<int>(start_.size());
  const int n = static_cast<int>(costs_.size());
  CurveFitResult result;
  result.parameter_names = names_;
  result.parameters = start_;
  result.num_parameters = p;
  result.num_residuals = n;
  result.residual_space = residual_space_;
  result.fixed.assign(p, false);
  result.standard_errors.assign(p, kNaN);
  result.covariance.assign(static_cast<std::size_t>(p) * p, kNaN);
  result.residual_variance = kNaN;
  result.r2 = kNaN;
  result.condition_number = kNaN;

  std::string error;
  if (!options.IsValid(p, &error)) {
    result.refusal = error;
    return result;
  }
  for (int i : options.fixed_parameters) result.fixed[i] = true;
  int p_free = 0;
  for (bool f : result.fixed) p_free += f ? 0 : 1;
  result.num_free_parameters = p_free;
  result.accepted = true;

  if (n <= p_free) {
    // Cannot even estimate s^2; solving would return an interpolant with no error estimate.
    Refuse("too few points: " + std::to_string(n) + " observations for " +
               std::to_string(p_free) + " free parameters (need at least " +
               std::to_string(p_free + 1) + ")",
           /*force=*/false,
           &result);
    return result;
  }

  // The problem does not own the cost functions: this object does, so Solve can be repeated.
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  double* x = result.parameters.data();
  for (ceres::CostFunction* c : costs_) {
    problem.AddResidualBlock(c, MakeLoss(options.loss, options.loss_scale), x);
  }
  if (p_free == 0) {
    problem.SetParameterBlockConstant(x);
  } else if (p_free < p) {
    problem.SetManifold(x, new ceres::SubsetManifold(p, options.fixed_parameters));
  }
  for (int i = 0; i < p; ++i) {
    if (result.fixed[i]) continue;
    if (!options.lower_bounds.empty() && options.lower_bounds[i]) {
      problem.SetParameterLowerBound(x, i, *options.lower_bounds[i]);
    }
    if (!options.upper_bounds.empty() && options.upper_bounds[i]) {
      problem.SetParameterUpperBound(x, i, *options.upper_bounds[i]);
    }
  }

  ceres::Solve(options.solver, &problem, &result.summary);
  if (!result.summary.IsSolutionUsable()) {
    result.accepted = false;
    result.refusal = "solver failed: " + result.summary.message;
    return result;
  }
  if (result.summary.termination_type == ceres::NO_CONVERGENCE) {
    result.warnings.push_back("solver did not converge in " +
                              std::to_string(options.solver.max_num_iterations) + " iterations");
  }

  // Statistics. Raw residuals (no loss) for R^2; Ceres' (loss-weighted) cost for s^2.
  std::vector<double> r;
  {
    ceres::Problem::EvaluateOptions eval;
    eval.apply_loss_function = false;
    double cost = 0.0;
    problem.Evaluate(eval, &cost, &r, nullptr, nullptr);
  }
  result.residual_variance = 2.0 * result.summary.final_cost / (n - p_free);
  {
    double wsum = 0.0, ybar = 0.0;
    for (int i = 0; i < n; ++i) {
      wsum += weights_[i];
      ybar += weights_[i] * observed_[i];
    }
    ybar /= wsum;
    double ss_tot = 0.0, ss_res = 0.0;
    for (int i = 0; i < n; ++i) {
      ss_tot += weights_[i] * (observed_[i] - ybar) * (observed_[i] - ybar);
      ss_res += r[i] * r[i];
    }
    result.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : kNaN;
  }

  // Bounds that hold the solution: the covariance is then that of the unconstrained problem.
  for (int i = 0; i < p; ++i) {
    if (result.fixed[i]) continue;
    const double v = result.parameters[i];
    const bool at_lower = !options.lower_bounds.empty() && options.lower_bounds[i] &&
                          std::abs(v - *options.lower_bounds[i]) <=
                              1e-10 * std::max(1.0, std::abs(v));
    const bool at_upper = !options.upper_bounds.empty() && options.upper_bounds[i] &&
                          std::abs(v - *options.upper_bounds[i]) <=
                              1e-10 * std::max(1.0, std::abs(v));
    if (at_lower || at_upper) {
      result.warnings.push_back("parameter " + names_[i] + " is at its " +
                                (at_lower ? "lower" : "upper") + " bound " + models::FormatSignificant(v) +
                                "; its standard error assumes the bound is not active");
    }
  }

  // Identifiability: condition number of the column-scaled Jacobian.
  if (p_free > 0) {
    result.condition_number = ScaledConditionNumber(FreeJacobian(&problem, result.fixed));
    if (!(result.condition_number <= options.max_condition_number)) {
      Refuse("ill-conditioned Jacobian: condition number " + models::FormatSignificant(result.condition_number) +
                 " of the scaled Jacobian exceeds " + models::FormatSignificant(options.max_condition_number) +
                 " (parameters not separately identifiable from these data)",
             options.force,
             &result);
    }
  } else {
    result.condition_number = 1.0;
  }

  // Covariance (Ceres, DENSE_SVD so that rank deficiency is detected, not hidden).
  for (int i = 0; i < p; ++i) {
    if (result.fixed[i]) result.standard_errors[i] = 0.0;
  }
  if (p_free == 0) {
    result.covariance.assign(static_cast<std::size_t>(p) * p, 0.0);
    result.covariance_available = true;
    return result;
  }
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  // Ceres tests rank on the *unscaled* Jacobian (sigma_min / sigma_max < sqrt(threshold)), which
  // refuses well-posed problems whose parameters differ by orders of magnitude (NIST Misra1b:
  // b1 ~ 338, b2 ~ 4e-4, lambda ratio 4e-15). Identifiability is judged above on the column-
  // scaled Jacobian; here the threshold is only the floor of a double-precision SVD of J
  // (sigma ratio 1e-14).
  cov_options.min_reciprocal_condition_number = 1e-28;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{x, x}};
  if (!covariance.Compute(blocks, &problem)) {
    result.warnings.push_back("covariance unavailable: the Jacobian is rank deficient");
    Refuse("rank-deficient Jacobian: the covariance cannot be computed", options.force, &result);
    return result;
  }
  std::vector<double> c(static_cast<std::size_t>(p) * p);
  covariance.GetCovarianceBlock(x, x, c.data());
  const double scale = options.noise_known ? 1.0 : result.residual_variance;
  for (double& v : c) v *= scale;
  result.covariance = c;
  for (int i = 0; i < p; ++i) result.standard_errors[i] = std::sqrt(c[i * p + i]);
  result.covariance_available = true;
  return result;
}

}  // namespace calib
