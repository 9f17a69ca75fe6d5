// ratchet calibrate INPUT... --model MODEL [--space log|linear] [--units kPa|MPa|psi] [--force]
//                   --out FILE                        (DESIGN §9; docs/calibration.md)
//
// Fits one model to table CSVs or to run directories and writes (or updates) a material file
// through app/formats/material_file.h, so that `ratchet export` reads exactly what is written.
// A fit the data cannot support is refused with a non-zero exit and the reason, unless --force,
// which writes it with the reason in `warnings`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <regex>

#include "app/cli/commands.h"
#include "app/cli/flag_number.h"
#include "app/io/csv.h"
#include "app/io/plot.h"
#include "app/calibrate/fit_tables.h"
#include "app/formats/lab_table.h"
#include "app/io/diagnostics.h"
#include "app/io/output_path.h"
#include "app/run/run_lock.h"
#include "app/formats/material_file.h"
#include "app/calibrate/run_laws.h"
#include "calibration/polynomial_fit.h"
#include "calibration/power_law.h"
#include "calibration/resilient_fit.h"
#include "models/catalog.h"
#include "models/fit_statistics.h"
#include "models/resilient.h"
#include "models/units.h"

namespace app {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kModels = {"k-theta",      "uzan",        "uzan-equal",
                                          "mepdg",        "nchrp-1-28a", "witczak-uzan",
                                          "poisson-poly", "mr-poly",     "strain-rate",
                                          "run-law"};

struct Args {
  std::vector<std::string> inputs;
  std::string model, space, units, out, name, loss = "none", delimiter, decimal;
  double loss_scale = 1.0;
  bool force = false, quiet = false;
  // strain-rate and run-law: which regimes count for a strain rate (default: ratcheting).
  std::vector<std::string> include_regimes;
  // run-law: the result, the factor and the factor's range.
  std::string result, factor;
  std::vector<double> factor_range;
};

// What a fit produced, ready for the material file.
struct Fitted {
  calib::CurveFitResult fit;
  std::string model, form;               // catalogue names
  std::optional<material::Units> units;  // nullopt for dimensionless laws
  std::map<std::string, double> constants;
  material::StressRange range;
  std::string theta_definition;
  models::StressBasis basis = models::StressBasis::kTriaxial;
  std::optional<models::ArithmeticFit> arithmetic;  // resilient models: R^2 and Se/Sy of M_R
  std::vector<Origin> origins;  // one per observation, to name a refused point's file and line
  std::vector<std::string> notes;  // added to warnings (exponents not fitted, ...)
  rio::PlotSpec plot;              // the data and the fitted law (written beside --out)
  rio::PlotSpec predicted;         // resilient models: predicted against measured M_R
};

// Data points grouped into one series each, plus the fitted law's values at the same x as
// lines (sorted by x within each group).
void AddGroupedSeries(rio::PlotSpec* plot,
                      const std::vector<std::string>& group,
                      const std::vector<double>& x,
                      const std::vector<double>& measured,
                      const std::vector<double>& fitted) {
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < x.size(); ++i) members[group[i]].push_back(i);
  for (auto& [name, idx] : members) {
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    rio::PlotSeries data{name, {}, {}, "points", false}, law{name + ", fit", {}, {}, "lines", false};
    for (std::size_t i : idx) {
      data.x.push_back(x[i]);
      data.y.push_back(measured[i]);
      law.x.push_back(x[i]);
      law.y.push_back(fitted[i]);
    }
    plot->series.push_back(data);
    plot->series.push_back(law);
  }
}

std::string UtcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

material::Interval Span(const std::vector<double>& v) {
  material::Interval i{v.front(), v.front()};
  for (double x : v) {
    i.min = std::min(i.min, x);
    i.max = std::max(i.max, x);
  }
  return i;
}

// "point 5: ..." in a library refusal, with the file and line of point 5 appended.
std::string WithOrigin(const std::string& message, const std::vector<Origin>& origins) {
  std::smatch m;
  static const std::regex kPoint("point ([0-9]+):");
  if (!std::regex_search(message, m, kPoint)) return message;
  const std::size_t i = std::stoul(m[1]) - 1;
  if (i >= origins.size()) return message;
  const Origin& o = origins[i];
  return message + " (" + o.file + (o.line > 0 ? ":" + std::to_string(o.line) : "") + ")";
}

std::optional<models::StressUnit> UnitOption(const std::string& s) {
  if (s.empty() || s == "P0") return std::nullopt;
  if (auto u = models::ParseStressUnit(s)) return u;
  throw CommandError("--units: '" + s + "' is not one of: " + models::StressUnitChoices() + ", P0");
}

models::StressUnit RunUnit(const RunSummary& r) {
  if (auto u = models::ParseStressUnit(r.stress_unit)) return *u;
  throw rio::InputError(r.path,
                        "loading.stress_unit: '" + r.stress_unit + "' is not one of: " +
                            models::StressUnitChoices());
}

labrec::TableFormat Format(const Args& a) {
  try {
    return labrec::ParseTableFormat(a.delimiter, a.decimal);
  } catch (const std::invalid_argument& e) {
    throw CommandError(e.what());
  }
}

calib::CurveFitOptions BaseOptions(const Args& a) {
  calib::CurveFitOptions o;
  o.force = a.force;
  o.loss = *calib::LossTypeFromString(a.loss);
  o.loss_scale = a.loss_scale;
  return o;
}

calib::ResidualSpace Space(const Args& a, calib::ResidualSpace def) {
  return a.space.empty() ? def : *calib::ResidualSpaceFromString(a.space);
}

Fitted FitResilient(const Args& a, bool runs) {
  const calib::ResilientModel model = *calib::ResilientModelFromString(a.model);
  Fitted f;
  f.model = model == calib::ResilientModel::kUzanEqual ? "uzan" : a.model;
  f.form = model == calib::ResilientModel::kUzanEqual ? "equal-exponents" : "normalised";
  std::vector<calib::ResilientPoint> pts;
  if (a.units == "P0") {
    throw CommandError("--units P0 is not available for resilient models: their normalising "
                       "stress (p_a) is a physical stress");
  }
  models::StressUnit unit = UnitOption(a.units).value_or(models::StressUnit::kKPa);
  if (runs) {
    std::optional<models::StressUnit> first;
    for (const std::string& dir : a.inputs) {
      const RunSummary r = ReadRunSummary(dir, {"resilient.M_R"});
      const models::StressUnit ru = RunUnit(r);
      if (!first) first = ru;
      if (a.units.empty()) unit = *first;
      pts.push_back(RunResilientPoint(r, models::StressFactor(ru, unit)));
      f.origins.push_back({r.path, 0});
    }
    f.theta_definition =
        "theta = sigma1 + sigma2 at peak = (2 + dsigma) P0 (2D biaxial trace, paper Eq. 25); "
        "sigma3 = P0, sigma_d = dsigma P0";
    f.basis = models::StressBasis::kBiaxial2d;
  } else {
    // The unit of each table: its headers or --units (refused when neither gives it); tables in
    // different labelled units are converted exactly into the first one's.
    std::optional<models::StressUnit> first;
    for (const std::string& path : a.inputs) {
      const ResilientData d = ReadResilientTable(path, UnitOption(a.units), Format(a));
      if (!first) first = d.unit;
      const double k = models::StressFactor(d.unit, *first);
      for (calib::ResilientPoint p : d.points) {
        p.sigma3 *= k;
        p.sigma_d *= k;
        p.theta *= k;
        p.tau_oct *= k;
        p.M_R *= k;
        pts.push_back(p);
      }
      if (d.unit != *first) {
        std::cerr << "ratchet calibrate: " << path << ": stresses converted from "
                  << models::ToString(d.unit) << " to " << models::ToString(*first) << '\n';
      }
      f.origins.insert(f.origins.end(), d.origins.begin(), d.origins.end());
    }
    unit = *first;
  }
  calib::ResilientFitOptions options;
  options.space = Space(a, calib::ResidualSpace::kLog);
  options.fit = BaseOptions(a);
  const double pa = models::AtmosphericPressure(unit);
  f.fit = calib::FitResilientModel(model, pts, pa, options).fit;
  f.units = material::Units::Of(unit);
  f.constants[calib::NormalisingStressName(model)] = pa;
  std::vector<double> s3, sd, th, tau;
  for (const calib::ResilientPoint& p : pts) {
    s3.push_back(p.sigma3);
    sd.push_back(p.sigma_d);
    th.push_back(p.theta);
    tau.push_back(p.tau_oct);
  }
  f.range.sigma3 = Span(s3);
  f.range.sigma_d = Span(sd);
  f.range.theta = Span(th);
  f.range.tau_oct = Span(tau);
  if (f.fit.accepted) {
    // M_R against theta per confining stress, with the model at the same states (Fig. 12).
    // Axes in MPa for kPa data (moduli of 1e5 kPa read badly), else in the data's unit.
    const models::StressUnit shown = unit == models::StressUnit::kKPa ? models::StressUnit::kMPa : unit;
    const double k = models::StressFactor(unit, shown);
    const std::string u(models::ToString(shown));
    std::vector<std::string> group;
    std::vector<double> measured, fitted, th_shown;
    for (const calib::ResilientPoint& p : pts) {
      std::ostringstream g;
      g << "sigma3 = " << std::setprecision(4) << p.sigma3 * k << " " << u;
      group.push_back(g.str());
      measured.push_back(p.M_R);
      fitted.push_back(calib::PredictResilientModulus(model, f.fit.parameters, p, pa));
      th_shown.push_back(p.theta * k);
    }
    f.arithmetic = models::ArithmeticFitStatistics(measured, fitted, f.fit.parameters.size());
    for (double& x : measured) x *= k;
    for (double& x : fitted) x *= k;
    f.plot.title = a.model + " fit: M_R against theta (lines: the model at each state)";
    f.plot.x_label = "theta [" + u + "]";
    f.plot.y_label = "M_R [" + u + "]";
    f.plot.log_x = f.plot.log_y = true;
    AddGroupedSeries(&f.plot, group, th_shown, measured, fitted);
    f.predicted.title = a.model + " fit: predicted against measured M_R";
    f.predicted.x_label = "measured M_R [" + u + "]";
    f.predicted.y_label = "predicted M_R [" + u + "]";
    const double lo = std::min(*std::min_element(measured.begin(), measured.end()),
                               *std::min_element(fitted.begin(), fitted.end()));
    const double hi = std::max(*std::max_element(measured.begin(), measured.end()),
                               *std::max_element(fitted.begin(), fitted.end()));
    f.predicted.series = {{"data", measured, fitted, "points", false},
                          {"predicted = measured", {lo, hi}, {lo, hi}, "lines", false}};
  }
  return f;
}

// zeta(dsigma) or M_R(dsigma), paper Sec. VII.B. In units of P0 unless --units asks for a
// physical unit (run directories: dsigma P0 and M_R P0 converted; tables are taken as given).
Fitted FitPolynomial(const Args& a, bool runs) {
  const bool poisson = a.model == "poisson-poly";
  const std::string y_name = poisson ? "zeta" : "M_R";
  Fitted f;
  f.model = a.model;
  f.form = "polynomial";
  std::vector<double> x, y;
  const std::optional<models::StressUnit> unit = UnitOption(a.units);
  if (runs) {
    for (const std::string& dir : a.inputs) {
      const RunSummary r = ReadRunSummary(dir, {poisson ? "resilient.zeta" : "resilient.M_R"});
      const double scale = unit ? r.P0 * models::StressFactor(RunUnit(r), *unit) : 1.0;
      x.push_back(r.dsigma * scale);
      y.push_back(poisson ? *r.zeta : *r.M_R * scale);
      f.origins.push_back({r.path, 0});
    }
  } else {
    for (const std::string& path : a.inputs) {
      const NumericTable t = ReadNumericTable(path, {"dsigma", y_name}, {true, !poisson}, Format(a));
      x.insert(x.end(), t.columns[0].begin(), t.columns[0].end());
      y.insert(y.end(), t.columns[1].begin(), t.columns[1].end());
      f.origins.insert(f.origins.end(), t.origins.begin(), t.origins.end());
    }
  }
  calib::PolynomialFitOptions options;
  options.space = Space(a, calib::ResidualSpace::kLinear);
  options.fit = BaseOptions(a);
  f.fit = calib::FitQuadratic(x, y, options);
  f.units = unit ? material::Units::Of(*unit) : material::Units::P0();
  f.range.dsigma = Span(x);
  if (f.fit.accepted && !x.empty()) {
    // The data and the fitted parabola against dsigma (Fig. 13).
    f.plot.title = a.model + " fit: " + y_name + " against the deviator amplitude";
    f.plot.x_label = unit ? "dsigma P0 [" + std::string(models::ToString(*unit)) + "]" : "dsigma [P0]";
    f.plot.y_label = y_name;
    f.plot.series.push_back({"data", x, y, "points", false});
    rio::PlotSeries law{"a + b x + c x^2", {}, {}, "lines", false};
    const double lo = *std::min_element(x.begin(), x.end());
    const double hi = *std::max_element(x.begin(), x.end());
    for (int i = 0; i <= 50; ++i) {
      const double xi = lo + (hi - lo) * i / 50.0;
      law.x.push_back(xi);
      law.y.push_back(models::Quadratic(f.fit.parameters.data(), xi));
    }
    f.plot.series.push_back(law);
  }
  return f;
}

// The regimes whose strain rate counts: --include-regimes adds to ratcheting.
std::set<std::string> Regimes(const Args& a) {
  std::set<std::string> r = DefaultRateRegimes();
  r.insert(a.include_regimes.begin(), a.include_regimes.end());
  return r;
}

// Eq. 27 with free exponents (or the single-factor laws when only one factor varies).
Fitted FitStrainRate(const Args& a, bool runs) {
  Fitted f;
  f.model = "strain-rate";
  std::vector<calib::StrainRatePoint> pts;
  if (runs) {
    const std::set<std::string> regimes = Regimes(a);
    for (const std::string& dir : a.inputs) {
      const RunSummary r =
          ReadRunSummary(dir, {"permanent.strain_rate", "loading.mu", "loading.kt_over_kn",
                               "loading.P0_over_kn"});
      // Only a steady rate belongs in the law (docs/scenes.md): other runs are left out, each
      // with one line, never a refusal of the whole set.
      std::string why;
      if (!regimes.count(r.regime)) {
        why = "regime " + (r.regime.empty() ? std::string("(none)") : r.regime) +
              " (only a steady rate counts; --include-regimes adds others)";
      } else if (!(*r.strain_rate > 0.0)) {
        std::ostringstream v;
        v << *r.strain_rate;
        why = "permanent.strain_rate.value is " + v.str() + " (a power law needs a rate > 0)";
      }
      if (!why.empty()) {
        std::cerr << "ratchet calibrate: " << dir << " left out: " << why << '\n';
        continue;
      }
      pts.push_back({*r.P0_over_kn, r.dsigma, *r.mu, *r.kt_over_kn, *r.strain_rate});
      f.origins.push_back({r.path, 0});
    }
    if (pts.empty()) {
      throw CommandError("no run has a steady strain rate to fit (every run was left out, see "
                         "above)",
                         "run more cycles until the rate is steady, or --include-regimes "
                         "decaying,undetermined to fit the rates as they are");
    }
  } else {
    for (const std::string& path : a.inputs) {
      const NumericTable t = ReadNumericTable(
          path, {"P0_over_kn", "dsigma", "mu", "kt_over_kn", "strain_rate"}, {true, true, true, true, true});
      for (std::size_t i = 0; i < t.origins.size(); ++i) {
        pts.push_back({t.columns[0][i], t.columns[1][i], t.columns[2][i], t.columns[3][i],
                       t.columns[4][i]});
      }
      f.origins.insert(f.origins.end(), t.origins.begin(), t.origins.end());
    }
  }
  calib::PowerLawFitOptions options;
  options.space = Space(a, calib::ResidualSpace::kLog);
  options.fit = BaseOptions(a);
  f.fit = calib::FitStrainRateLaw(pts, options);
  const int exponents = f.fit.num_parameters - 1;
  if (exponents == 1) {
    f.form = f.fit.parameter_names[1].substr(4);  // exp_mu -> mu (catalogue forms p0, dsigma, mu, kt)
  } else {
    f.form = "combined";
    if (exponents < 4) {
      f.notes.push_back("exponents of the factors that do not vary are held at 0 (not fitted): "
                        "the law is valid only at their values in the data");
    }
  }
  std::vector<double> ds;
  for (const calib::StrainRatePoint& p : pts) ds.push_back(p.dsigma);
  if (!ds.empty()) f.range.dsigma = Span(ds);
  if (f.fit.accepted) {
    // Measured rate against the law's prediction (Eq. 27; cf. Figs. 9-11): on the diagonal when
    // the law holds.
    rio::PlotSeries data{"runs", {}, {}, "points", false}, diagonal{"law = data", {}, {}, "lines", false};
    for (const calib::StrainRatePoint& p : pts) {
      double y = f.fit.Value("C");
      for (std::size_t k = 1; k < f.fit.parameter_names.size(); ++k) {
        const std::string& n = f.fit.parameter_names[k];
        const double factor = n == "exp_p0" ? p.P0_over_kn : n == "exp_dsigma" ? p.dsigma
                              : n == "exp_mu" ? p.mu : p.kt_over_kn;
        y *= std::pow(factor, f.fit.parameters[k]);
      }
      data.x.push_back(y);
      data.y.push_back(p.rate);
    }
    if (!data.x.empty()) {
      const double lo = std::min(*std::min_element(data.x.begin(), data.x.end()),
                                 *std::min_element(data.y.begin(), data.y.end()));
      const double hi = std::max(*std::max_element(data.x.begin(), data.x.end()),
                                 *std::max_element(data.y.begin(), data.y.end()));
      diagonal.x = {lo, hi};
      diagonal.y = {lo, hi};
    }
    f.plot.title = "strain-rate law (Eq. 27): measured against predicted";
    f.plot.x_label = "law [1/cycle]";
    f.plot.y_label = "measured d gamma / dN [1/cycle]";
    f.plot.log_x = f.plot.log_y = true;
    f.plot.series = {data, diagonal};
  }
  return f;
}

// result = C factor^exponent over run directories (app/calibrate/run_laws.h).
Fitted FitRunLawModel(const Args& a, bool runs) {
  if (!runs) {
    throw CommandError("--model run-law fits run directories or sweep directories",
                       "its results and factors are summary.yaml keys (docs/calibration.md)");
  }
  const std::optional<RunResult> result = RunResultFromString(a.result);
  const std::optional<RunFactor> factor = RunFactorFromString(a.factor);
  if (!result || !factor) {
    throw CommandError("--model run-law needs --result and --factor");
  }
  RunLawOptions o;
  o.regimes = Regimes(a);
  if (a.factor_range.size() == 2) {
    o.factor_min = a.factor_range[0];
    o.factor_max = a.factor_range[1];
  }
  o.fit.space = Space(a, calib::ResidualSpace::kLog);
  o.fit.fit = BaseOptions(a);
  const RunLawFit law = FitRunLaw(a.inputs, *result, *factor, o);
  for (const std::string& why : law.left_out) {
    std::cerr << "ratchet calibrate: " << why.substr(0, why.find(": ")) << " left out: "
              << why.substr(why.find(": ") + 2) << '\n';
  }
  Fitted f;
  f.model = "run-law";
  f.form = a.result + "-vs-" + a.factor;
  if (!law.fit) {
    f.fit.accepted = false;
    f.fit.refusal = law.refusal;
    return f;
  }
  f.fit = *law.fit;
  // Catalogue coefficient names: C and exponent.
  f.fit.parameter_names = {"C", "exponent"};
  for (const RunLawPoint& p : law.used) f.origins.push_back({p.dir, 0});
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
    fitted.y.push_back(f.fit.parameters[0] * std::pow(x, f.fit.parameters[1]));
  }
  f.plot.title = a.result + " against " + a.factor + ": power law";
  f.plot.x_label = a.factor;
  f.plot.y_label = a.result;
  f.plot.log_x = f.plot.log_y = true;
  f.plot.series = {data, fitted};
  return f;
}

material::ModelEntry Entry(const Fitted& f) {
  const models::FormInfo* info = models::FindForm(f.model, f.form);
  if (!info) throw CommandError("internal: no catalogue form " + f.model + "/" + f.form);
  material::ModelEntry e;
  e.model = f.model;
  e.form = f.form;
  const calib::CurveFitResult& r = f.fit;
  bool covariance_ok = r.covariance_available;
  for (const models::CoefficientInfo& c : info->coefficients) {
    material::Estimate est;
    est.value = 0.0;  // a catalogue coefficient the fit does not have (held at 0, see notes)
    for (std::size_t i = 0; i < r.parameter_names.size(); ++i) {
      if (r.parameter_names[i] == c.name) {
        est.value = r.parameters[i];
        est.std_error = r.standard_errors[i];
      }
    }
    if (!std::isfinite(est.value)) throw CommandError("fit produced a non-finite " + std::string(c.name));
    e.coefficients.push_back({std::string(c.name), est});
  }
  if (info->coefficients.size() != r.parameter_names.size()) covariance_ok = false;
  if (covariance_ok) {
    const std::size_t p = r.parameter_names.size();
    for (std::size_t i = 0; i < p; ++i) {
      std::vector<double> row(r.covariance.begin() + static_cast<long>(i * p),
                              r.covariance.begin() + static_cast<long>((i + 1) * p));
      for (double v : row) covariance_ok = covariance_ok && std::isfinite(v);
      e.covariance.push_back(row);
    }
    if (!covariance_ok) e.covariance.clear();
  }
  if (info->needs_units) e.units = f.units;
  e.constants = f.constants;
  e.residual_space = calib::ToString(r.residual_space);
  if (std::isfinite(r.r2)) e.r2 = r.r2;
  if (f.arithmetic) {
    e.r2_arithmetic = f.arithmetic->r2;
    e.se_over_sy = f.arithmetic->se_over_sy;
  }
  e.n_points = r.num_residuals;
  e.warnings = f.notes;
  e.warnings.insert(e.warnings.end(), r.warnings.begin(), r.warnings.end());
  e.theta_definition = f.theta_definition;
  if (info->resilient) e.stress_basis = f.basis;
  e.stress_range = f.range;
  return e;
}

// A sweep directory (DIR/index.csv + DIR/members/) stands for its finished members, in index
// order; failed or pending members are left out with a note on stderr.
std::vector<std::string> ExpandSweeps(const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  for (const std::string& in : inputs) {
    const fs::path index = fs::path(in) / "index.csv";
    if (!fs::is_directory(in) || !fs::exists(index) || !fs::is_directory(fs::path(in) / "members")) {
      out.push_back(in);
      continue;
    }
    const rio::CsvTable t = rio::ReadCsv(index.string());
    rio::DiagnosticList d;
    rio::RequireColumns(t, {"id", "status"}, &d);
    d.ThrowIfAny();
    const auto id = static_cast<std::size_t>(t.ColumnIndex("id"));
    const auto status = static_cast<std::size_t>(t.ColumnIndex("status"));
    for (const auto& row : t.rows) {
      if (row[status] == "done") {
        out.push_back((fs::path(in) / "members" / row[id]).string());
      } else {
        std::cerr << "ratchet calibrate: " << in << ": member " << row[id] << " left out ("
                  << row[status] << ")\n";
      }
    }
  }
  return out;
}

void Run(const Args& given) {
  Args a = given;
  a.inputs = ExpandSweeps(given.inputs);
  if (a.inputs.empty()) throw CommandError("no finished runs to calibrate");
  int dirs = 0;
  for (const std::string& in : a.inputs) {
    if (!fs::exists(in)) throw rio::InputError(in, "no such file or directory");
    dirs += fs::is_directory(in) ? 1 : 0;
  }
  // The same file or run directory twice would count its points twice.
  std::map<std::string, std::string> seen;
  for (const std::string& in : a.inputs) {
    std::error_code ec;
    const std::string key = fs::weakly_canonical(in, ec).string();
    auto [it, fresh] = seen.emplace(ec ? in : key, in);
    if (!fresh) {
      throw CommandError("input " + in + " is given twice" +
                             (it->second != in ? " (also as " + it->second + ")" : std::string()) +
                             ": each file or run counts once; give it once");
    }
  }
  if (dirs != 0 && dirs != static_cast<int>(a.inputs.size())) {
    throw CommandError("inputs mix table CSVs and run directories; calibrate one kind at a time",
                       "their stress states are defined differently (docs/calibration.md)");
  }
  const bool runs = dirs > 0;
  Fitted f;
  if (calib::ResilientModelFromString(a.model)) {
    f = FitResilient(a, runs);
  } else if (a.model == "poisson-poly" || a.model == "mr-poly") {
    f = FitPolynomial(a, runs);
  } else if (a.model == "run-law") {
    f = FitRunLawModel(a, runs);
  } else {
    f = FitStrainRate(a, runs);
  }
  if (!f.fit.accepted) {
    throw CommandError(a.model + " fit refused: " + WithOrigin(f.fit.refusal, f.origins),
                       a.force ? std::string()
                               : "--force writes a fit the identifiability guard refuses, with "
                                 "the reason in warnings (invalid data and too few points cannot "
                                 "be forced)");
  }

  material::MaterialFile m;
  if (fs::exists(a.out)) {
    m = material::ReadMaterialFile(a.out);  // add or replace this model, keep the others
  } else {
    m.name = a.name.empty() ? fs::path(a.inputs.front()).stem().string() : a.name;
    std::string source;
    for (const std::string& in : a.inputs) source += (source.empty() ? "" : ", ") + in;
    m.source = source;
  }
  if (!a.name.empty()) m.name = a.name;
  material::Provenance prov;
  prov.version = Version();
  prov.command = "ratchet calibrate";
  for (const std::string& in : a.inputs) prov.command += " " + in;
  prov.command += " --model " + a.model;
  if (!a.space.empty()) prov.command += " --space " + a.space;
  if (!a.units.empty()) prov.command += " --units " + a.units;
  if (a.force) prov.command += " --force";
  prov.command += " --out " + a.out;
  prov.inputs = a.inputs;
  prov.created = UtcNow();
  m.provenance = prov;
  material::ModelEntry entry = Entry(f);
  bool replaced = false;
  for (material::ModelEntry& e : m.models) {
    if (e.model == entry.model) {
      e = entry;
      replaced = true;
    }
  }
  if (!replaced) m.models.push_back(entry);
  material::WriteMaterialFile(a.out, m);
  // The data and the fitted law, beside the material file: MATERIAL_<model>.png, and for the
  // resilient models MATERIAL_<model>_predicted.png (predicted against measured).
  std::string png;
  for (const auto& [spec, suffix] : {std::pair{&f.plot, ""}, std::pair{&f.predicted, "_predicted"}}) {
    if (spec->series.empty()) continue;
    const fs::path out(a.out);
    const std::string file =
        (out.parent_path() / (out.stem().string() + "_" + a.model + suffix + ".png")).string();
    if (rio::GnuplotAvailable()) {
      try {
        rio::WritePlot(*spec, file);
        png += (png.empty() ? "" : ", ") + file;
      } catch (const std::exception& e) {
        std::cerr << "ratchet: warning: plot not written: " << e.what() << '\n';
      }
    } else {
      std::cerr << "ratchet: warning: gnuplot not found; no plot written\n";
      break;
    }
  }

  if (!a.quiet) {
    std::cout << entry.model << " (" << entry.form << "), " << f.fit.num_residuals
              << " points, r2 = " << f.fit.r2 << ", " << entry.residual_space << " space";
    if (entry.r2_arithmetic) std::cout << "; arithmetic R2 = " << *entry.r2_arithmetic;
    if (entry.se_over_sy) std::cout << ", Se/Sy = " << *entry.se_over_sy;
    std::cout << '\n';
    for (std::size_t i = 0; i < entry.coefficients.size(); ++i) {
      const auto& [name, est] = entry.coefficients[i];
      std::cout << "  " << name << " = " << est.value << " +- " << est.std_error;
      if (const auto ci = entry.Confidence95(i)) {
        std::cout << "  (95 % CI " << ci->min << " to " << ci->max << ")";
      }
      std::cout << '\n';
    }
    for (const std::string& w : entry.warnings) std::cout << "warning: " << w << '\n';
    std::cout << "wrote " << a.out << (png.empty() ? "" : ", " + png) << '\n';
  }
}

}  // namespace

void RegisterCalibrate(CLI::App& cli) {
  auto* cmd = cli.add_subcommand(
      "calibrate", "Fit a resilient or permanent model to tables or run directories");
  auto a = std::make_shared<Args>();
  std::string models;
  for (const std::string& m : kModels) models += (models.empty() ? "" : ", ") + m;
  cmd->add_option("inputs", a->inputs,
                  "table CSVs (sigma3, sigma_d, M_R [, theta, tau_oct]; or the model's columns, "
                  "docs/calibration.md) or run directories")
      ->required();
  cmd->add_option("--model", a->model, "one of: " + models)->required()->check(CLI::IsMember(kModels));
  cmd->add_option("--space", a->space, "residual space (default: log, linear for polynomials)")
      ->check(CLI::IsMember({"log", "linear"}));
  cmd->add_option("--units", a->units,
                  "stress unit of table columns without a unit in their header (sigma3 [kPa]) and "
                  "of the result: kPa, MPa, psi (no default: an unlabelled table needs it); for "
                  "run directories, converts from loading.stress_unit; P0 for polynomials in "
                  "units of the confining pressure");
  cmd->add_option("--delimiter", a->delimiter,
                  "column separator of table CSVs: ',' (default), ';' or tab");
  cmd->add_option("--decimal", a->decimal, "decimal mark of table CSVs: '.' (default) or ','");
  cmd->add_option("--loss", a->loss, "robust loss: none, huber, cauchy")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}));
  cmd->add_option("--loss-scale", a->loss_scale, "scale of the robust loss, in residual units")
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--name", a->name, "material name (default: the first input's name)");
  cmd->add_option("--out", a->out, "material file to write (an existing one gets this model "
                                   "added or replaced)")
      ->required();
  cmd->add_option("--include-regimes", a->include_regimes,
                  "strain-rate, run-law: regimes whose strain rate counts besides ratcheting "
                  "(decaying, undetermined, shakedown, collapse; docs/scenes.md)")
      ->delimiter(',')
      ->check(CLI::IsMember({"ratcheting", "decaying", "undetermined", "shakedown", "collapse"}));
  std::string results, factors;
  for (const std::string& r : RunResultNames()) results += (results.empty() ? "" : ", ") + r;
  for (const std::string& x : RunFactorNames()) factors += (factors.empty() ? "" : ", ") + x;
  cmd->add_option("--result", a->result, "run-law: the run result, one of: " + results)
      ->check(CLI::IsMember(RunResultNames()));
  cmd->add_option("--factor", a->factor, "run-law: the factor, one of: " + factors)
      ->check(CLI::IsMember(RunFactorNames()));
  cmd->add_option("--factor-range", a->factor_range,
                  "run-law: only runs with the factor in MIN,MAX (e.g. Fig. 15: 0,0.1)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_flag("--force", a->force,
                "write a fit the identifiability guard refuses, with the reason in warnings");
  cmd->add_flag("--quiet", a->quiet, "no report on stdout");
  cmd->callback([a]() {
    rio::RefuseOutputOverInput(a->out, a->inputs, "--out");
    // The material file is read, given this model and written back: one calibrate at a time.
    const DirLock lock = DirLock::ForFile(a->out);
    Run(*a);
  });
}

}  // namespace app
