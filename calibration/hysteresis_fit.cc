#include "calibration/hysteresis_fit.h"

#include <ceres/dynamic_autodiff_cost_function.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "models/hysteresis.h"

namespace calib {

namespace {

// gamma*_obs (+ centre offset) - gamma*_model of Eq. 18 (loading) or Eq. 19 (unloading).
// Parameter block: {B_L, B_U, M_R, centre offsets...}.
struct BranchResidual {
  BranchResidual(double q_star, double gamma_star, double dsigma, bool loading, int centre_index)
      : q_star_(q_star),
        gamma_star_(gamma_star),
        dsigma_(dsigma),
        loading_(loading),
        centre_index_(centre_index) {}

  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    const T* p = parameters[0];
    const T inv_mr = 1.0 / p[2];
    const T model = loading_ ? models::HysteresisLoading(p[0], inv_mr, q_star_, dsigma_)
                             : models::HysteresisUnloading(p[1], inv_mr, q_star_, dsigma_);
    T observed = T(gamma_star_);
    if (centre_index_ >= 0) observed += p[centre_index_];
    residual[0] = observed - model;
    return true;
  }

 private:
  double q_star_, gamma_star_, dsigma_;
  bool loading_;
  int centre_index_;  // index of this cycle's centre offset in the block, -1 for Eq. 16 as is
};

constexpr int kStride = 4;

HysteresisVariant FitVariant(const std::vector<const ScaledLoop*>& loops,
                             double dsigma,
                             LoopCentre centre,
                             std::optional<double> fixed_mr,
                             const CurveFitOptions& base) {
  double mean_gamma_r = 0.0;
  for (const ScaledLoop* l : loops) mean_gamma_r += l->gamma_R;
  mean_gamma_r /= static_cast<double>(loops.size());
  const double mr_start = fixed_mr ? *fixed_mr : dsigma / mean_gamma_r;

  std::vector<std::string> names = {"B_L", "B_U", "M_R"};
  std::vector<double> start = {0.0, 0.0, mr_start};
  if (centre == LoopCentre::kFitted) {
    for (const ScaledLoop* l : loops) {
      names.push_back("centre_" + std::to_string(l->label));
      start.push_back(0.0);
    }
  }
  const int p = static_cast<int>(names.size());
  CurveFitProblem problem(names, start);
  problem.set_residual_space(ResidualSpace::kLinear);
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const ScaledLoop& l = *loops[k];
    const int ci = centre == LoopCentre::kFitted ? 3 + static_cast<int>(k) : -1;
    auto add = [&](double q, double g, bool loading) {
      auto* cost = new ceres::DynamicAutoDiffCostFunction<BranchResidual, kStride>(
          new BranchResidual(q, g, dsigma, loading, ci));
      cost->AddParameterBlock(p);
      cost->SetNumResiduals(1);
      problem.AddObservation(cost, g);
    };
    for (std::size_t i = 0; i < l.q_loading.size(); ++i) {
      add(l.q_loading[i], l.gamma_star_loading[i], true);
    }
    for (std::size_t i = 0; i < l.q_unloading.size(); ++i) {
      add(l.q_unloading[i], l.gamma_star_unloading[i], false);
    }
  }
  CurveFitOptions options = base;
  options.lower_bounds.clear();
  options.upper_bounds.clear();
  options.fixed_parameters.clear();
  if (fixed_mr) options.fixed_parameters = {2};

  HysteresisVariant v;
  v.fit = problem.Solve(options);
  v.B_L = v.fit.parameters[0];
  v.B_U = v.fit.parameters[1];
  v.M_R = v.fit.parameters[2];
  v.B_L_stderr = v.fit.standard_errors[0];
  v.B_U_stderr = v.fit.standard_errors[1];
  v.M_R_stderr = v.fit.standard_errors[2];
  v.A_H_fit = models::HysteresisAreaExact(v.B_L, v.B_U, dsigma);
  v.A_H_paper_eq20 = models::HysteresisAreaPaperEq20(v.B_L, v.B_U, dsigma);
  return v;
}

}  // namespace

std::optional<LoopCentre> LoopCentreFromString(const std::string& s) {
  if (s == "eq16") return LoopCentre::kEq16;
  if (s == "fitted") return LoopCentre::kFitted;
  return std::nullopt;
}

std::string ToString(LoopCentre c) { return c == LoopCentre::kEq16 ? "eq16" : "fitted"; }

HysteresisResult FitHysteresis(const LoopSeries& series, const HysteresisOptions& options) {
  const std::vector<Cycle> cycles = SplitCycles(series);
  HysteresisResult out;
  out.centre = options.centre;
  out.dsigma_inferred = !(options.dsigma > 0.0);
  out.dsigma = out.dsigma_inferred ? InferDeviatorAmplitude(series, cycles) : options.dsigma;
  if (!(out.dsigma > 0.0) || !std::isfinite(out.dsigma)) {
    throw std::invalid_argument("hysteresis fit: the loading amplitude dsigma must be > 0");
  }

  for (const Cycle& c : cycles) {
    HysteresisCycle hc;
    hc.loop = ScaleCycle(series, c, out.dsigma);
    if (!(hc.loop.gamma_R > 0.0)) {
      std::ostringstream w;
      w << "cycle " << c.label << " left out: it recovers no strain on unloading (gamma_R = "
        << hc.loop.gamma_R << ")";
      out.warnings.push_back(w.str());
      continue;
    }
    const std::vector<const ScaledLoop*> one = {&hc.loop};
    hc.shared = FitVariant(one, out.dsigma, options.centre, std::nullopt, options.fit);
    hc.fixed_mr = FitVariant(one, out.dsigma, options.centre, hc.loop.M_R_eq14, options.fit);
    out.cycles.push_back(std::move(hc));
  }

  if (out.cycles.empty()) {
    throw std::invalid_argument("hysteresis fit: no cycle recovers strain on unloading");
  }
  // Steady window: as given, else the second half of the complete cycles.
  const int n = static_cast<int>(out.cycles.size());
  out.first_cycle = options.first_cycle ? *options.first_cycle : out.cycles[n / 2].loop.label;
  out.last_cycle = options.last_cycle ? *options.last_cycle : out.cycles[n - 1].loop.label;
  std::vector<const ScaledLoop*> window;
  for (const HysteresisCycle& hc : out.cycles) {
    if (hc.loop.label >= out.first_cycle && hc.loop.label <= out.last_cycle) {
      window.push_back(&hc.loop);
    }
  }
  if (window.empty()) {
    throw std::invalid_argument("hysteresis fit: no complete cycle in the steady window [" +
                                std::to_string(out.first_cycle) + ", " +
                                std::to_string(out.last_cycle) + "]");
  }
  out.window_cycles = static_cast<int>(window.size());
  double mean_gamma_r = 0.0, mean_area = 0.0;
  for (const ScaledLoop* l : window) {
    mean_gamma_r += l->gamma_R;
    mean_area += l->A_H_loop;
  }
  mean_gamma_r /= static_cast<double>(window.size());
  mean_area /= static_cast<double>(window.size());
  double var_area = 0.0;
  for (const ScaledLoop* l : window) var_area += (l->A_H_loop - mean_area) * (l->A_H_loop - mean_area);
  const double m = static_cast<double>(window.size());
  out.A_H_loop = mean_area;
  out.A_H_loop_stderr = window.size() > 1 ? std::sqrt(var_area / (m - 1.0) / m) : 0.0;
  out.M_R_eq14 = out.dsigma / mean_gamma_r;
  out.shared = FitVariant(window, out.dsigma, options.centre, std::nullopt, options.fit);
  out.fixed_mr = FitVariant(window, out.dsigma, options.centre, out.M_R_eq14, options.fit);
  return out;
}

}  // namespace calib
