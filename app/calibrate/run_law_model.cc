#include "app/calibrate/run_law_model.h"

#include <cmath>
#include <iostream>
#include <string>
#include <utility>

#include "app/calibrate/run_laws.h"
#include "app/io/command_error.h"

namespace app {

namespace {

RunLawFit FitLaw(const CalibrateOptions& a) {
  const std::optional<RunResult> result = RunResultFromString(a.result);
  const std::optional<RunFactor> factor = RunFactorFromString(a.factor);
  if (!result || !factor) {
    throw CommandError("--model run-law needs --result and --factor");
  }
  RunLawOptions o;
  o.regimes = RateRegimes(a);
  o.pool_trend = a.pool_trend;
  o.shakedown_rate = a.shakedown_rate;
  if (a.factor_range.size() == 2) {
    o.factor_min = a.factor_range[0];
    o.factor_max = a.factor_range[1];
  }
  o.fit.space = SpaceOption(a, calib::ResidualSpace::kLog);
  o.fit.fit = BaseFitOptions(a);
  const RunLawFit law = FitRunLaw(a.inputs, *result, *factor, o);
  for (const std::string& what : law.reclassified) {
    std::cerr << "ratchet calibrate: " << what << '\n';
  }
  for (const std::string& why : law.left_out) {
    std::cerr << "ratchet calibrate: " << why.substr(0, why.find(": "))
              << " left out: " << why.substr(why.find(": ") + 2) << '\n';
  }
  if (law.pooled) std::cerr << "ratchet calibrate: " << Describe(*law.pooled) << '\n';
  return law;
}

// The runs and the fitted power law over the factor's span, log-log.
void AddPlot(const CalibrateOptions& a, const RunLawFit& law, Fitted* f) {
  std::vector<double> xs;
  rio::PlotSeries data{"runs", {}, {}, "points", false}, fitted{"fit", {}, {}, "lines", false};
  for (const RunLawPoint& p : law.used) {
    xs.push_back(p.factor);
    data.x.push_back(p.factor);
    data.y.push_back(p.value);
  }
  const material::Interval span = Span(xs);
  constexpr int kCurve = 50;
  for (int i = 0; i <= kCurve; ++i) {
    const double x = span.min * std::pow(span.max / span.min, static_cast<double>(i) / kCurve);
    fitted.x.push_back(x);
    fitted.y.push_back(f->fit.parameters[0] * std::pow(x, f->fit.parameters[1]));
  }
  const auto [result_word, result_axis] = RunNamePlotLabel(a.result);
  const auto [factor_word, factor_axis] = RunNamePlotLabel(a.factor);
  f->plot.title = result_word + " against " + factor_word + ": power law";
  f->plot.x_label = factor_axis;
  f->plot.y_label = result_axis;
  f->plot.log_x = f->plot.log_y = true;
  f->plot.series = {data, fitted};
}

}  // namespace

Fitted FitRunLawModel(const CalibrateOptions& a, bool runs) {
  if (!runs) {
    throw CommandError("--model run-law fits run directories or sweep directories",
                       "its results and factors are summary.yaml keys (docs/calibration.md)");
  }
  const RunLawFit law = FitLaw(a);
  Fitted f;
  f.form = models::FindForm(models::Model::kRunLaw, a.result + "-vs-" + a.factor);
  if (f.form == nullptr) {
    throw CommandError("internal: no catalogue run-law form " + a.result + "-vs-" + a.factor);
  }
  if (!law.fit) {
    f.fit.accepted = false;
    f.fit.refusal = law.refusal;
    return f;
  }
  f.fit = *law.fit;
  // Catalogue coefficient names: C and exponent.
  f.fit.parameter_names = {"C", "exponent"};
  for (const RunLawPoint& p : law.used) f.origins.push_back({p.dir, 0});
  AddPlot(a, law, &f);
  return f;
}

}  // namespace app
