#include "app/calibrate/run_laws.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "app/io/diagnostics.h"
#include "dem/biaxial/cycle_analysis.h"
#include "app/run/summary.h"
#include "models/numbers.h"

namespace app {

namespace {

namespace fs = std::filesystem;

struct Entry {
  const char* name;
  const char* section;
  const char* key;
};

// In enum order.
constexpr Entry kResults[] = {{"strain_rate", "permanent", "strain_rate"},
                              {"M_R", "resilient", "M_R"},
                              {"M_R_kPa", "resilient", "M_R_kPa"},
                              {"zeta", "resilient", "zeta"},
                              {"A_H", "energy", "A_H_loop"},
                              {"B_L", "hysteresis", "B_L"},
                              {"B_U", "hysteresis", "B_U"}};
constexpr Entry kFactors[] = {{"dsigma", "loading", "dsigma"},
                              {"P0_over_kn", "loading", "P0_over_kn"},
                              {"mu", "loading", "mu"},
                              {"kt_over_kn", "loading", "kt_over_kn"},
                              {"kn", "loading", "kn"},
                              {"solid_fraction", "loading", "solid_fraction_start"},
                              {"t0", "loading", "period_ts"}};

template <std::size_t N>
std::vector<std::string> Names(const Entry (&table)[N]) {
  std::vector<std::string> v;
  for (const Entry& e : table) v.emplace_back(e.name);
  return v;
}

// A number at section.key of a summary: a scalar, or the value of a {value, stderr} map.
// `absent` says why there is none: "absent", or "not measured (the reason of summary.yaml)" for
// {value: ~, reason: ...} or `key: ~` with `key_reason` (app/run/summary.cc).
std::optional<double> Number(const YAML::Node& root, const Entry& e, double* stderr_,
                             std::string* absent = nullptr) {
  YAML::Node n = SummaryNode(root, {e.section, e.key});
  std::string ignored;
  if (absent == nullptr) absent = &ignored;
  *absent = "absent";
  const std::string reason_key = std::string(e.key) + "_reason";
  const YAML::Node reason =
      n.IsMap() ? SummaryNode(root, {e.section, e.key, "reason"})
                : SummaryNode(root, {e.section, reason_key.c_str()});
  if (reason.IsDefined() && reason.IsScalar()) *absent = "not measured (" + reason.Scalar() + ")";
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  if (n.IsMap()) {
    if (stderr_ && n["stderr"].IsDefined() && n["stderr"].IsScalar()) {
      try {
        *stderr_ = n["stderr"].as<double>();
      } catch (const YAML::Exception&) {
        *stderr_ = 0.0;
      }
    }
    n.reset(n["value"]);
    if (!n.IsDefined()) return std::nullopt;
  }
  if (!n.IsScalar()) return std::nullopt;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace

const std::vector<std::string>& RunResultNames() {
  static const std::vector<std::string> v = Names(kResults);
  return v;
}
const std::vector<std::string>& RunFactorNames() {
  static const std::vector<std::string> v = Names(kFactors);
  return v;
}
std::optional<RunResult> RunResultFromString(const std::string& s) {
  for (std::size_t i = 0; i < std::size(kResults); ++i) {
    if (s == kResults[i].name) return static_cast<RunResult>(i);
  }
  return std::nullopt;
}
std::optional<RunFactor> RunFactorFromString(const std::string& s) {
  for (std::size_t i = 0; i < std::size(kFactors); ++i) {
    if (s == kFactors[i].name) return static_cast<RunFactor>(i);
  }
  return std::nullopt;
}
std::string ToString(RunResult r) { return kResults[static_cast<std::size_t>(r)].name; }
std::string ToString(RunFactor f) { return kFactors[static_cast<std::size_t>(f)].name; }
std::string ResultKey(RunResult r) {
  const Entry& e = kResults[static_cast<std::size_t>(r)];
  return std::string(e.section) + "." + e.key;
}
std::string FactorKey(RunFactor f) {
  const Entry& e = kFactors[static_cast<std::size_t>(f)];
  return std::string(e.section) + "." + e.key;
}

const std::set<std::string>& DefaultRateRegimes() {
  static const std::set<std::string> r = {"ratcheting"};
  return r;
}

namespace {

// permanent.decay_exponent of a summary ({value, stderr}; NaN when absent or null).
biaxial::Estimate DecayExponent(const YAML::Node& root) {
  static constexpr Entry kDecay{"decay_exponent", "permanent", "decay_exponent"};
  biaxial::Estimate e;
  if (const std::optional<double> v = Number(root, kDecay, &e.stderr_)) e.value = *v;
  return e;
}

// A window {first_cycle, last_cycle} of a summary's permanent block (0, 0 when absent).
void Window(const YAML::Node& root, const char* key, int* first, int* last) {
  const YAML::Node w = SummaryNode(root, {"permanent", key});
  *first = *last = 0;
  if (!w.IsMap()) return;
  try {
    if (w["first_cycle"].IsScalar()) *first = w["first_cycle"].as<int>();
    if (w["last_cycle"].IsScalar()) *last = w["last_cycle"].as<int>();
  } catch (const YAML::Exception&) {
    *first = *last = 0;
  }
}

using models::kNaN;

// RunLawOptions::shakedown_rate: the run's regime re-derived from its summary's strain rate,
// decay exponent and M_R by the lab's own regime tests (biaxial::ClassifyRegime) under the
// law's threshold and the trend tolerance. `why` gets the test's reason.
std::string RederivedRegime(const YAML::Node& root, const biaxial::Estimate& alpha,
                            const RunLawOptions& options, std::string* why) {
  biaxial::SteadyState s;
  double se = kNaN;
  const std::optional<double> rate = Number(root, kResults[0], &se);
  s.strain_rate.value = rate ? *rate : kNaN;
  s.strain_rate.stderr_ = rate ? se : kNaN;
  const std::optional<double> mr = Number(root, kResults[1], nullptr);
  s.M_R.value = mr ? *mr : kNaN;
  s.trend.decay_exponent = alpha;
  s.trend.fitted = std::isfinite(alpha.value) && std::isfinite(alpha.stderr_);
  if (!s.trend.fitted) s.trend.note = "no decay exponent in summary.yaml";
  Window(root, "rate_window", &s.rate_first_cycle, &s.rate_last_cycle);
  Window(root, "trend_window", &s.trend.first_cycle, &s.trend.last_cycle);
  biaxial::AnalysisDef def;
  def.shakedown_rate = *options.shakedown_rate;
  def.max_decay_exponent = options.trend_tolerance;
  return biaxial::ToString(biaxial::ClassifyRegime(s, def, why));
}

// An undetermined run that may join the group test (RunLawOptions::pool_trend): a rate two
// standard errors above zero, M_R > 0, and a decay exponent measured (finite, with an error)
// that is neither clearly falling (alpha - 2 s > t: decaying) nor clearly growing
// (alpha + 2 s < -t). What is left of `undetermined` is exactly "not resolved" (cycle_analysis.h).
bool UnresolvedTrend(const YAML::Node& root, const biaxial::Estimate& a, double tolerance) {
  double se = 0.0;
  const std::optional<double> rate = Number(root, kResults[0], &se);
  const std::optional<double> mr = Number(root, kResults[1], nullptr);
  return rate && std::isfinite(*rate) && *rate > 0.0 && *rate > 2.0 * se && mr && *mr > 0.0 &&
         std::isfinite(a.value) && std::isfinite(a.stderr_) && a.stderr_ > 0.0 &&
         a.value - 2.0 * a.stderr_ <= tolerance && a.value + 2.0 * a.stderr_ >= -tolerance;
}

// The group test of pool_trend: the candidates count when the group is steady, and are left
// out with the group's outcome otherwise.
void PoolTrends(const RunLawOptions& options,
                const std::vector<biaxial::Estimate>& alphas,
                std::vector<RunLawPoint>* pending,
                RunLawFit* out) {
  const biaxial::PooledTrend g = biaxial::PoolDecayExponents(alphas, options.trend_tolerance);
  out->pooled = g;
  const std::string why = Describe(g) + " (tolerance " +
                          models::FormatSignificant(options.trend_tolerance) + ")";
  for (RunLawPoint& p : *pending) {
    if (g.steady) {
      p.regime = "undetermined, steady as a group";
      out->used.push_back(p);
    } else {
      out->left_out.push_back(p.dir + ": regime undetermined (its trend is not resolved, and the " +
                              "group test does not show a steady rate: " + why + ")");
    }
  }
}

// The power law over the runs that count (at least 3), or the refusal.
void FitUsed(const RunLawOptions& options, RunLawFit* out) {
  if (out->used.size() < 3) {
    out->refusal = std::to_string(out->used.size()) + " run" +
                   (out->used.size() == 1 ? "" : "s") +
                   " count, 3 are needed for an exponent with an error";
    return;
  }
  calib::PowerLawPredictor pred{ToString(out->factor), {}, ToString(out->factor)};
  std::vector<double> y;
  for (const RunLawPoint& p : out->used) {
    pred.values.push_back(p.factor);
    y.push_back(p.value);
  }
  calib::CurveFitResult fit = calib::FitPowerLaw({pred}, y, options.fit);
  if (!fit.accepted) {
    out->refusal = fit.refusal;
    return;
  }
  out->fit = fit;
}

}  // namespace

std::string Describe(const biaxial::PooledTrend& g) {
  // Fewer than two usable exponents: no test was made (its figures would all be nan).
  if (g.runs < 2 || g.dof < 1) {
    return "group trend test not made: " + std::to_string(g.runs) + " run" +
           (g.runs == 1 ? "" : "s") + " with a measured decay exponent, it needs two or more";
  }
  return "group trend test over " + std::to_string(g.runs) + " runs: decay exponent " +
         models::FormatSignificant(g.decay_exponent.value) + " +- " +
         models::FormatSignificant(g.decay_exponent.stderr_) + ", chi2 " +
         models::FormatSignificant(g.chi2) + " on " + std::to_string(g.dof) +
         " degrees of freedom (p = " + models::FormatSignificant(g.p_value) + "): " +
         (g.steady       ? "steady as a group"
          : g.consistent ? "not shown steady within the tolerance"
                         : "the runs do not share one trend");
}

RunLawFit FitRunLaw(const std::vector<std::string>& run_dirs,
                    RunResult result,
                    RunFactor factor,
                    const RunLawOptions& options) {
  RunLawFit out;
  out.result = result;
  out.factor = factor;
  const Entry& re = kResults[static_cast<std::size_t>(result)];
  const Entry& fe = kFactors[static_cast<std::size_t>(factor)];
  std::vector<RunLawPoint> pending;       // pool_trend candidates
  std::vector<biaxial::Estimate> alphas;  // decay exponents of the counted runs and candidates
  for (const std::string& dir : run_dirs) {
    const std::string path = (fs::path(dir) / "summary.yaml").string();
    if (!fs::exists(path)) throw rio::InputError(dir, "not a run directory: summary.yaml is missing");
    YAML::Node root;
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw rio::InputError(path, "not readable as YAML: " + std::string(e.what()));
    }
    RunLawPoint p;
    p.dir = dir;
    const YAML::Node regime = SummaryNode(root, {"permanent", "regime"});
    p.regime = regime.IsScalar() ? regime.Scalar() : "";
    std::string x_absent, y_absent;
    const std::optional<double> x = Number(root, fe, nullptr, &x_absent);
    const std::optional<double> y = Number(root, re, &p.stderr_, &y_absent);
    auto leave = [&](const std::string& why) { out.left_out.push_back(dir + ": " + why); };
    const biaxial::Estimate alpha = DecayExponent(root);
    if (result == RunResult::kStrainRate && options.shakedown_rate) {
      std::string why;
      const std::string rederived = RederivedRegime(root, alpha, options, &why);
      if (rederived != p.regime) {
        out.reclassified.push_back(dir + ": regime " + rederived + " with shakedown_rate " +
                                   models::FormatSignificant(*options.shakedown_rate) +
                                   " (summary.yaml: " +
                                   (p.regime.empty() ? std::string("(none)") : p.regime) +
                                   "): " + why);
        p.regime = rederived;
      }
    }
    bool candidate = false;  // pool_trend: counted only if the group is steady
    if (result == RunResult::kStrainRate && !options.regimes.count(p.regime)) {
      candidate = options.pool_trend && p.regime == "undetermined" &&
                  UnresolvedTrend(root, alpha, options.trend_tolerance);
      if (!candidate) {
        leave("regime " + (p.regime.empty() ? std::string("(none)") : p.regime) +
              " (only a steady rate counts; --include-regimes adds others" +
              (options.pool_trend ? ", and its trend cannot join the group test" : "") + ")");
        continue;
      }
    }
    if (!x || !std::isfinite(*x) || !(*x > 0)) {
      leave(FactorKey(factor) + " is " +
            (x ? models::FormatSignificant(*x) : x_absent) +
            " (a power law needs a factor > 0)");
      continue;
    }
    if (*x < options.factor_min || *x > options.factor_max) {
      leave(ToString(factor) + " = " + models::FormatSignificant(*x) +
            " is outside the law's range [" + models::FormatSignificant(options.factor_min) + ", " +
            models::FormatSignificant(options.factor_max) + "]");
      continue;
    }
    if (!y || !std::isfinite(*y) || !(*y > 0)) {
      leave(ResultKey(result) + " is " +
            (y ? models::FormatSignificant(*y) : y_absent) +
            " (a power law needs a result > 0)");
      continue;
    }
    p.factor = *x;
    p.value = *y;
    if (candidate) {
      pending.push_back(p);
    } else {
      out.used.push_back(p);
    }
    if (candidate || p.regime == "ratcheting") alphas.push_back(alpha);
  }
  if (!pending.empty()) PoolTrends(options, alphas, &pending, &out);
  FitUsed(options, &out);
  return out;
}

std::pair<std::string, std::string> RunNamePlotLabel(const std::string& key) {
  static const std::pair<const char*, std::pair<const char*, const char*>> kNames[] = {
      {"strain_rate", {"strain rate", "strain rate [1/cycle]"}},
      {"M_R", {"M_R", "M_R [P0]"}},
      {"M_R_kPa", {"M_R", "M_R [kPa]"}},
      {"zeta", {"ζ", "ζ"}},
      {"A_H", {"A_H", "A_H (loop area / P0)"}},
      {"B_L", {"B_L", "B_L"}},
      {"B_U", {"B_U", "B_U"}},
      {"dsigma", {"Δσ", "Δσ [P0]"}},
      {"P0_over_kn", {"P0/k_n", "P0/k_n"}},
      {"mu", {"μ", "μ"}},
      {"kt_over_kn", {"k_t/k_n", "k_t/k_n"}},
      {"kn", {"k_n", "k_n [N/m]"}},
      {"solid_fraction", {"solid fraction", "solid fraction at the start of cycling"}},
      {"t0", {"t_0", "t_0 [t_s]"}}};
  for (const auto& [name, label] : kNames) {
    if (key == name) return {label.first, label.second};
  }
  return {key, key};
}

}  // namespace app
