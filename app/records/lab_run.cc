#include "app/records/lab_run.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "app/formats/material_file.h"
#include "app/io/atomic_file.h"
#include "app/io/command_error.h"
#include "app/io/csv.h"
#include "app/io/plot.h"
#include "calibration/resilient_fit.h"
#include "models/catalog.h"
#include "models/coefficients.h"
#include "models/fit_statistics.h"
#include "models/numbers.h"

namespace records {

namespace {

using rio::FormatDouble;

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const std::string& x : v) {
    if (!s.empty()) s += sep;
    s += x;
  }
  return s;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

int DeviationCount(const Reduction& r) {
  int n = 0;
  for (const auto& s : r.sequences) {
    for (const auto& f : s.flags) n += f.rfind("deviates", 0) == 0;
  }
  return n;
}

std::string NowUtc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

material::Interval Span(const std::vector<double>& v) {
  return {*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

struct FitOutcome {
  std::string model;
  bool accepted = false;
  std::string refusal;
  std::optional<material::ModelEntry> entry;
};

FitOutcome Fit(models::ResilientModel model,
               const std::vector<const SequenceResult*>& seqs,
               models::StressUnit unit,
               models::StressBasis basis,
               bool force) {
  FitOutcome out;
  out.model = std::string(models::ToString(model));
  std::vector<calib::ResilientPoint> pts;
  std::vector<double> s3, sd, th, tau;
  for (const SequenceResult* s : seqs) {
    // The sequence's invariants in the records' basis (records.h: triaxial, or biaxial-2d).
    pts.push_back({s->sigma3, s->sigma_d, s->theta, s->tau_oct, s->M_R});
    s3.push_back(s->sigma3);
    sd.push_back(s->sigma_d);
    th.push_back(s->theta);
    tau.push_back(s->tau_oct);
  }
  if (pts.empty()) {
    out.refusal = "no usable sequences";
    return out;
  }
  const double pa = models::AtmosphericPressure(unit);
  calib::ResilientFitOptions opt;
  opt.fit.force = force;
  const calib::ResilientFitResult r = calib::FitResilientModel(model, pts, pa, opt);
  out.accepted = r.fit.accepted;
  out.refusal = r.fit.refusal;
  if (!r.fit.accepted) return out;
  material::ModelEntry e;
  e.form = &models::ResilientForm(model);
  for (std::size_t i = 0; i < r.fit.parameters.size(); ++i) {
    e.coefficients.emplace_back(r.fit.parameter_names[i],
                                material::Estimate{r.fit.parameters[i], r.fit.standard_errors[i]});
  }
  e.units = material::Units::Of(unit);
  e.stress_basis = basis;
  if (basis == models::StressBasis::kBiaxial2d) {
    e.theta_definition =
        "theta = 2 sigma3 + sigma_d (biaxial-2d: the 2D trace without the contact stress, "
        "sigma_d the cyclic deviator; a DEM protocol record)";
  }
  e.constants[calib::NormalisingStressName(model)] = r.normalising_stress;
  e.residual_space = calib::ToString(r.fit.residual_space);
  e.r2 = r.fit.r2;
  {
    std::vector<double> measured, predicted;
    for (const calib::ResilientPoint& q : pts) {
      measured.push_back(q.M_R);
      predicted.push_back(calib::PredictResilientModulus(model, r.fit.parameters, q, pa));
    }
    if (const auto a = models::ArithmeticFitStatistics(measured, predicted, r.fit.parameters.size())) {
      e.r2_arithmetic = a->r2;
      e.se_over_sy = a->se_over_sy;
    }
  }
  e.n_points = r.fit.num_residuals;
  e.warnings = r.fit.warnings;
  e.stress_range.sigma3 = Span(s3);
  e.stress_range.sigma_d = Span(sd);
  e.stress_range.theta = Span(th);
  e.stress_range.tau_oct = Span(tau);
  const std::size_t p = r.fit.parameters.size();
  if (r.fit.covariance_available && r.fit.covariance.size() == p * p) {
    bool finite = true;
    for (double c : r.fit.covariance) finite = finite && std::isfinite(c);
    if (finite) {
      for (std::size_t i = 0; i < p; ++i) {
        e.covariance.emplace_back(r.fit.covariance.begin() + static_cast<long>(i * p),
                                  r.fit.covariance.begin() + static_cast<long>((i + 1) * p));
      }
    }
  }
  for (auto& [n, est] : e.coefficients) {
    if (!std::isfinite(est.std_error)) est.std_error = models::kNaN;
  }
  out.entry = e;
  return out;
}

struct StressUnitShown {
  models::StressUnit unit;
  double factor;  // value in `unit` = value in the records' unit * factor
};

StressUnitShown Shown(models::StressUnit records) {
  const models::StressUnit u = records == models::StressUnit::kKPa ? models::StressUnit::kMPa : records;
  return {u, models::StressFactor(records, u)};
}

// The accepted fit with the lowest AICc (material::RelativeAicc; the same data for every fit),
// or nullptr.
const FitOutcome* BestFit(const std::vector<FitOutcome>& fits) {
  const FitOutcome* best = nullptr;
  for (const FitOutcome& f : fits) {
    if (!f.entry || !material::RelativeAicc(*f.entry)) continue;
    if (!best || *material::RelativeAicc(*f.entry) < *material::RelativeAicc(*best->entry)) best = &f;
  }
  return best;
}

double ModelAt(const material::ModelEntry& e, double sigma3, double sigma_d) {
  // A biaxial-2d law at (sigma3, sigma_d): the triaxial state of the same theta and sigma_d,
  // 3 s + sigma_d = 2 sigma3 + sigma_d (models::ResilientModulusAt takes triaxial states).
  if (e.stress_basis == models::StressBasis::kBiaxial2d) sigma3 = 2.0 * sigma3 / 3.0;
  models::ModelCoefficients c;
  c.form = &e.Info();
  c.values = e.Values();
  c.unit = e.units ? std::optional<models::StressUnit>(e.units->unit) : std::nullopt;
  for (const auto& [k, v] : e.constants) c.reference = v;
  return models::ResilientModulusAt(c, sigma3, sigma_d);
}

// M_R against theta, one series per confining stress (sigma3 rounded to 2 % of its value),
// and the model of lowest AICc drawn at the same states: every model the lab fits depends on
// sigma_d too, so it is drawn through its values at the measured (sigma3, sigma_d), not as one
// curve in theta. Empty when no sequence is usable.
rio::PlotSpec MrThetaPlot(const Reduction& red,
                          const FitOutcome* best,
                          const StressUnitShown& shown,
                          models::StressBasis basis) {
  const std::string unit(models::ToString(shown.unit));
  rio::PlotSpec spec;
  spec.title =
      "Resilient modulus (AASHTO T 307, mean of the last 5 cycles)" +
      (best ? "; lines: " + best->model + " at each sequence (lowest AICc)" : std::string());
  // The records' basis (records.h): a DEM protocol record's theta is the 2D trace (Eq. 25).
  spec.x_label = std::string(basis == models::StressBasis::kBiaxial2d
                                 ? "bulk stress theta = sigma_d + 2 sigma_3 (biaxial-2d) ["
                                 : "bulk stress theta = sigma_d + 3 sigma_3 [") +
                 unit + "]";
  spec.y_label = "M_R [" + unit + "]";
  spec.log_x = spec.log_y = true;
  std::map<long, std::vector<const SequenceResult*>> by_s3;
  for (const SequenceResult& s : red.sequences) {
    if (s.usable) by_s3[std::lround(std::log(std::max(s.sigma3, 1e-12)) * 50.0)].push_back(&s);
  }
  for (auto& [k, seqs] : by_s3) {
    std::sort(seqs.begin(), seqs.end(), [](const SequenceResult* x, const SequenceResult* y) {
      return x->theta < y->theta;
    });
    const std::string s3 = models::FormatSignificant(seqs.front()->sigma3 * shown.factor, 4);
    rio::PlotSeries data{"sigma_3 = " + s3 + " " + unit, {}, {}, "points", false};
    rio::PlotSeries law{"", {}, {}, "lines", false};
    law.title = best ? best->model + ", sigma_3 = " + s3 : "";
    for (const SequenceResult* q : seqs) {
      data.x.push_back(q->theta * shown.factor);
      data.y.push_back(q->M_R * shown.factor);
      if (best) {
        law.x.push_back(q->theta * shown.factor);
        law.y.push_back(ModelAt(*best->entry, q->sigma3, q->sigma_d) * shown.factor);
      }
    }
    spec.series.push_back(data);
    if (best) spec.series.push_back(law);
  }
  return spec;
}

// Predicted against measured M_R over the usable sequences, every accepted model, with the line
// of equality. Empty when no model was accepted or the values do not span a range.
rio::PlotSpec PredictedMeasuredPlot(const Reduction& red,
                                    const std::vector<FitOutcome>& fits,
                                    const StressUnitShown& shown) {
  const std::string unit(models::ToString(shown.unit));
  rio::PlotSpec pm;
  pm.title = "Predicted against measured M_R (usable sequences)";
  pm.x_label = "measured M_R [" + unit + "]";
  pm.y_label = "predicted M_R [" + unit + "]";
  double lo = 1e300, hi = 0.0;
  for (const FitOutcome& f : fits) {
    if (!f.entry) continue;
    rio::PlotSeries series{
        f.model + (f.entry->r2_arithmetic
                       ? " (R2 = " + models::FormatSignificant(*f.entry->r2_arithmetic, 4) + ")"
                       : ""),
        {},
        {},
        "points",
        false};
    for (const SequenceResult& q : red.sequences) {
      if (!q.usable) continue;
      series.x.push_back(q.M_R * shown.factor);
      series.y.push_back(ModelAt(*f.entry, q.sigma3, q.sigma_d) * shown.factor);
      lo = std::min({lo, series.x.back(), series.y.back()});
      hi = std::max({hi, series.x.back(), series.y.back()});
    }
    pm.series.push_back(series);
  }
  if (pm.series.empty() || !(hi > lo)) return {};
  pm.series.push_back({"predicted = measured", {lo, hi}, {lo, hi}, "lines", false});
  return pm;
}

// Permanent strain against the cumulative cycle number (DEM: gamma_p against the cycle).
rio::PlotSpec PermanentStrainPlot(const LabRecords& rec) {
  rio::PlotSpec spec;
  spec.title = rec.kind == RecordKind::kDemCycles ? "Permanent deviatoric strain (DEM)"
                                                  : "Permanent axial strain";
  spec.x_label = "load cycles N (cumulative)";
  spec.y_label = rec.kind == RecordKind::kDemCycles ? "gamma_p" : "eps_p";
  rio::PlotSeries s;
  s.title = spec.y_label;
  s.style = "lines";
  double n = 0.0;
  for (const CycleRecord& c : rec.cycles) {
    n = rec.kind == RecordKind::kDemCycles ? static_cast<double>(c.cycle) : n + 1.0;
    s.x.push_back(n);
    s.y.push_back(c.eps_p);
  }
  spec.series.push_back(s);
  return spec;
}

void WritePlot(const rio::PlotSpec& spec, const std::string& png, LabOutcome* out) {
  rio::WritePlot(spec, png);
  out->written.push_back(png);
}

// DIR/mr_theta.png, DIR/predicted_measured.png, DIR/eps_p.png (lab_run.h) when they have data.
// Axes in MPa for kPa records (moduli of 1e5 kPa read badly), else in the records' unit.
void WritePlots(const LabRecords& rec,
                const Reduction& red,
                const std::vector<FitOutcome>& fits,
                const std::string& dir,
                LabOutcome* out,
                std::vector<std::string>* notes) {
  if (!rio::GnuplotAvailable()) {
    notes->push_back("plots skipped: gnuplot not found on PATH");
    return;
  }
  const StressUnitShown shown = Shown(rec.unit);
  if (!red.sequences.empty()) {
    const rio::PlotSpec mr = MrThetaPlot(red, BestFit(fits), shown, rec.basis);
    if (!mr.series.empty()) WritePlot(mr, dir + "/mr_theta.png", out);
    const rio::PlotSpec pm = PredictedMeasuredPlot(red, fits, shown);
    if (!pm.series.empty()) WritePlot(pm, dir + "/predicted_measured.png", out);
  }
  if (rec.has_eps_p) WritePlot(PermanentStrainPlot(rec), dir + "/eps_p.png", out);
}

// DIR/reduction.csv and DIR/mr_table.csv (lab_run.h); the usable sequences, and the count of
// flagged ones in out->flagged_sequences.
std::vector<const SequenceResult*> WriteReductionTables(const std::string& records_path,
                                                        const LabOptions& o,
                                                        const Protocol& protocol,
                                                        const std::string& unit,
                                                        const Reduction& red,
                                                        LabOutcome* out) {
  std::vector<const SequenceResult*> usable;
  std::ostringstream t;
  t << "# ratchet lab " << o.program_version << ": " << records_path << ", protocol "
    << protocol.name << ", stresses and M_R in " << unit << "; M_R = mean of sigma_d/eps_r over "
    << "the last " << protocol.last_cycles_averaged << " cycles\n";
  t << rio::CsvLine({"sequence",
                     "sigma3",
                     "sigma_d",
                     "theta",
                     "tau_oct",
                     "M_R",
                     "M_R_sd",
                     "cycles",
                     "cycles_used",
                     "usable",
                     "protocol_sigma3",
                     "protocol_sigma_d",
                     "flags"})
    << '\n';
  for (const SequenceResult& s : red.sequences) {
    t << rio::CsvLine({std::to_string(s.sequence),
                       FormatDouble(s.sigma3),
                       FormatDouble(s.sigma_d),
                       FormatDouble(s.theta),
                       FormatDouble(s.tau_oct),
                       FormatDouble(s.M_R),
                       FormatDouble(s.M_R_sd),
                       std::to_string(s.cycles),
                       std::to_string(s.cycles_used),
                       s.usable ? "1" : "0",
                       s.protocol ? FormatDouble(s.protocol->sigma3) : "",
                       s.protocol ? FormatDouble(s.protocol->sigma_cyclic) : "",
                       Join(s.flags, "; ")})
      << '\n';
    if (s.usable) usable.push_back(&s);
    if (!s.flags.empty()) ++out->flagged_sequences;
  }
  rio::WriteFileAtomically(o.out_dir + "/reduction.csv", t.str());
  out->written.push_back(o.out_dir + "/reduction.csv");
  // The usable sequences only: the table `ratchet calibrate` takes.
  std::ostringstream m;
  m << "# ratchet lab " << o.program_version << ": usable sequences of " << records_path
    << " (reduction.csv has all, with flags); stresses and M_R in " << unit << "\n";
  m << rio::CsvLine({"sequence", "sigma3", "sigma_d", "theta", "tau_oct", "M_R"}) << '\n';
  for (const SequenceResult* s : usable) {
    m << rio::CsvLine({std::to_string(s->sequence),
                       FormatDouble(s->sigma3),
                       FormatDouble(s->sigma_d),
                       FormatDouble(s->theta),
                       FormatDouble(s->tau_oct),
                       FormatDouble(s->M_R)})
      << '\n';
  }
  rio::WriteFileAtomically(o.out_dir + "/mr_table.csv", m.str());
  out->written.push_back(o.out_dir + "/mr_table.csv");
  return usable;
}

// DIR/cycles.csv (lab_run.h).
void WriteCyclesTable(const LabRecords& rec, const std::string& dir, LabOutcome* out) {
  std::ostringstream c;
  c << rio::CsvLine({"sequence", "cycle", "sigma3", "sigma_d", "eps_r", "eps_p", "M_R", "line"})
    << '\n';
  for (const CycleRecord& r : rec.cycles) {
    c << rio::CsvLine({std::to_string(r.sequence),
                       std::to_string(r.cycle),
                       FormatDouble(r.sigma3),
                       FormatDouble(r.sigma_d),
                       FormatDouble(r.eps_r),
                       FormatDouble(r.eps_p),
                       FormatDouble(r.eps_r > 0.0 ? r.sigma_d / r.eps_r : models::kNaN),  // no modulus
                       std::to_string(r.line)})
      << '\n';
  }
  rio::WriteFileAtomically(dir + "/cycles.csv", c.str());
  out->written.push_back(dir + "/cycles.csv");
}

// Magnitude checks of the reduction (unit-like factors against the protocol, sigma_max given
// as sigma_d) travel with every fitted model as a warning, so that an export stops on them;
// the warning, or "" when there is none.
std::string MagnitudeWarning(const Reduction& red) {
  std::vector<std::string> magnitude;
  for (const SequenceResult& s : red.sequences) {
    for (const auto& f : s.flags) {
      if (f.find("mixed up?") != std::string::npos ||
          f.find("given as the cyclic") != std::string::npos) {
        magnitude.push_back("sequence " + std::to_string(s.sequence) + ": " + f);
      }
    }
  }
  if (magnitude.empty()) return "";
  return "magnitude check: " + std::to_string(magnitude.size()) +
         " protocol deviation(s) by a unit-like factor or sigma_max given as sigma_d (first: " +
         magnitude.front() +
         "); the stresses may be in the wrong unit or column: check the "
         "header units / --units and the deviator column (all in lab_summary.yaml)";
}

// DIR/material.yaml with the accepted fits and the shakedown range, when a fit was accepted.
void WriteMaterial(const std::string& records_path,
                   const LabOptions& o,
                   const LabRecords& rec,
                   const Reduction& red,
                   const std::vector<FitOutcome>& fits,
                   LabOutcome* out,
                   std::vector<std::string>* notes) {
  material::MaterialFile mf;
  mf.name = o.material_name.empty() ? std::filesystem::path(records_path).stem().string() : o.material_name;
  mf.source = records_path;
  mf.provenance = material::Provenance{"ratchet", o.program_version, o.command_line, {records_path}, NowUtc()};
  for (const FitOutcome& f : fits) {
    if (f.entry) mf.models.push_back(*f.entry);
  }
  if (!red.shakedown.empty()) {
    const ShakedownResult& s = red.shakedown.front();
    mf.shakedown = material::Shakedown{std::string(models::ToString(s.range)), s.eps_p_first,
                                       s.eps_p_last, s.criterion};
  }
  if (!mf.models.empty()) {
    material::WriteMaterialFile(o.out_dir + "/material.yaml", mf);
    out->written.push_back(o.out_dir + "/material.yaml");
  } else if (rec.kind != RecordKind::kDemCycles) {
    notes->push_back("no material.yaml: no fit was accepted");
  }
}

const char* KindName(RecordKind k) {
  return k == RecordKind::kPerCycle      ? "per-cycle"
         : k == RecordKind::kTimeSeries  ? "time-series"
         : k == RecordKind::kPerSequence ? "per-sequence"
                                         : "dem-cycles";
}

// The records and protocol blocks of lab_summary.yaml.
void SummaryInputs(const std::string& records_path,
                   const LabOptions& o,
                   const LabRecords& rec,
                   const Reduction& red,
                   const Protocol& protocol,
                   std::ostream& y) {
  y << "records:\n  file: " << Quote(records_path);
  y << "\n  metadata:";
  if (rec.metadata.empty()) y << " []";
  for (const auto& l : rec.metadata) y << "\n    - " << Quote(l);
  y << "\n  kind: " << KindName(rec.kind) << "\n  units: " << models::ToString(rec.unit)
    << "\n  cycles: " << rec.cycles.size() << "\n  sequences: " << red.sequences.size()
    << "\n  stress_basis: " << models::ToString(rec.basis) << "\n";
  y << "protocol:\n  name: " << Quote(protocol.name) << "\n  standard: " << Quote(protocol.standard)
    << "\n  chosen: " << (o.protocol == "auto" ? "auto (fewest deviations)" : Quote(o.protocol))
    << "\n  material: " << Quote(protocol.material)
    << "\n  primary_units: " << models::ToString(protocol.primary_unit);
  if (protocol.pulse) {
    y << "\n  pulse: {shape: " << protocol.pulse->shape << ", load_s: "
      << FormatDouble(protocol.pulse->load_s) << ", rest_s: " << FormatDouble(protocol.pulse->rest_s)
      << "}";
  }
  y << "\n  note: "
    << Quote(protocol.check.empty() ? "tables from secondary sources: check against the standard's text"
                                    : protocol.check)
    << "\n";
}

// The fits block of lab_summary.yaml.
void SummaryFits(const std::vector<FitOutcome>& fits, std::ostream& y) {
  y << "fits:\n";
  for (const FitOutcome& f : fits) {
    y << "  " << f.model << ":\n    accepted: " << (f.accepted ? "true" : "false") << "\n";
    if (!f.accepted) y << "    refusal: " << Quote(f.refusal) << "\n";
    if (!f.entry) continue;
    y << "    r2: " << FormatDouble(*f.entry->r2) << "\n    n_points: " << *f.entry->n_points
      << "\n";
    if (f.entry->r2_arithmetic)
      y << "    r2_arithmetic: " << FormatDouble(*f.entry->r2_arithmetic) << "\n";
    if (f.entry->se_over_sy) y << "    se_over_sy: " << FormatDouble(*f.entry->se_over_sy) << "\n";
    if (const auto aicc = material::RelativeAicc(*f.entry))
      y << "    aicc: " << FormatDouble(*aicc) << "\n";
    for (std::size_t i = 0; i < f.entry->coefficients.size(); ++i) {
      const auto& [n, e] = f.entry->coefficients[i];
      y << "    " << n << ": {value: " << FormatDouble(e.value)
        << ", stderr: " << FormatDouble(e.std_error);
      if (const auto ci = f.entry->Confidence95(i)) {
        y << ", ci95: [" << FormatDouble(ci->min) << ", " << FormatDouble(ci->max) << "]";
      }
      y << "}\n";
    }
  }
}

// DIR/lab_summary.yaml (lab_run.h): what was read, detected, flagged, skipped, fitted and
// classified, and the files written before it.
void WriteSummary(const std::string& records_path,
                  const LabOptions& o,
                  const LabRecords& rec,
                  const Reduction& red,
                  const Protocol& protocol,
                  const std::vector<FitOutcome>& fits,
                  const std::vector<std::string>& notes,
                  LabOutcome* out) {
  std::ostringstream y;
  y << "# ratchet lab summary (app/records/lab_run.h)\n";
  SummaryInputs(records_path, o, rec, red, protocol, y);
  y << "notes:\n";
  for (const auto& n : notes) y << "  - " << Quote(n) << "\n";
  y << "skipped:\n";
  for (const auto& s : rec.skipped) y << "  - " << Quote(s) << "\n";
  y << "flags:\n";
  for (const auto& f : red.flags) y << "  - " << Quote(f) << "\n";
  for (const SequenceResult& s : red.sequences) {
    for (const auto& f : s.flags) y << "  - " << Quote("sequence " + std::to_string(s.sequence) + ": " + f) << "\n";
  }
  SummaryFits(fits, y);
  y << "shakedown:\n";
  if (red.shakedown.empty()) {
    y << "  range: null\n  note: " << Quote(red.shakedown_note) << "\n";
  } else {
    const ShakedownResult& s = red.shakedown.front();
    y << "  range: " << models::ToString(s.range) << "\n  sequence: " << s.sequence
      << "\n  eps_p_3000: " << FormatDouble(s.eps_p_first) << "\n  eps_p_5000: " << FormatDouble(s.eps_p_last)
      << "\n  criterion: " << Quote(s.criterion) << "\n";
  }
  y << "outputs:\n";
  for (const auto& w : out->written) y << "  - " << Quote(w) << "\n";
  rio::WriteFileAtomically(o.out_dir + "/lab_summary.yaml", y.str());
  out->written.push_back(o.out_dir + "/lab_summary.yaml");
}

// One report line of an accepted fit: coefficients with standard errors and intervals, and the
// statistics.
std::string FitLine(const FitOutcome& f) {
  std::string c;
  for (std::size_t i = 0; i < f.entry->coefficients.size(); ++i) {
    const auto& [n, e] = f.entry->coefficients[i];
    c += " " + n + " = " + models::FormatSignificant(e.value, 4) + " +- " +
         models::FormatSignificant(e.std_error, 4);
    if (const auto ci = f.entry->Confidence95(i))
      c += " [95 % CI " + models::FormatSignificant(ci->min, 4) + ", " +
           models::FormatSignificant(ci->max, 4) + "]";
  }
  std::string stats =
      ", R2 = " + models::FormatSignificant(*f.entry->r2, 4) + " (" + f.entry->residual_space + ")";
  if (f.entry->r2_arithmetic)
    stats += ", arithmetic R2 = " + models::FormatSignificant(*f.entry->r2_arithmetic, 4);
  if (f.entry->se_over_sy)
    stats += ", Se/Sy = " + models::FormatSignificant(*f.entry->se_over_sy, 4);
  if (const auto aicc = material::RelativeAicc(*f.entry))
    stats += ", AICc = " + models::FormatSignificant(*aicc, 4);
  return "  fit " + f.model + ":" + c + stats;
}

// The short report of LabOutcome::report; counts accepted fits into out->accepted_fits.
void Report(const std::string& records_path,
            const LabRecords& rec,
            const Reduction& red,
            const Protocol& protocol,
            std::size_t usable,
            const std::vector<FitOutcome>& fits,
            const std::vector<std::string>& notes,
            LabOutcome* out) {
  out->report.push_back(records_path + ": " + std::to_string(rec.cycles.size()) + " cycles, " +
                        std::to_string(red.sequences.size()) + " sequences (" +
                        std::string(models::ToString(rec.unit)) + "), protocol " + protocol.name);
  if (!protocol.check.empty()) out->report.push_back("  protocol: " + protocol.check);
  for (const auto& n : notes) out->report.push_back("  " + n);
  if (!rec.skipped.empty())
    out->report.push_back("  skipped " + std::to_string(rec.skipped.size()) +
                          " row(s)/cycle(s): see lab_summary.yaml");
  if (rec.kind != RecordKind::kDemCycles) {
    out->report.push_back("  " + std::to_string(usable) + " sequences used for fits, " +
                          std::to_string(out->flagged_sequences) + " flagged (see reduction.csv)");
  }
  for (const auto& f : red.flags) out->report.push_back("  flag: " + f);
  for (const FitOutcome& f : fits) {
    if (f.entry) {
      out->report.push_back(FitLine(f));
      ++out->accepted_fits;
    } else {
      out->report.push_back("  fit " + f.model + ": refused: " + f.refusal);
    }
  }
  if (red.shakedown.empty()) {
    out->report.push_back("  shakedown range: not available: " + red.shakedown_note);
  } else {
    const auto& s = red.shakedown.front();
    out->report.push_back("  shakedown range " + std::string(models::ToString(s.range)) + " (" +
                          std::string(models::Describe(s.range)) +
                          "): eps_p(5000) - eps_p(3000) = " +
                          models::FormatSignificant(s.eps_p_last - s.eps_p_first, 4) +
                          "; thresholds to be checked against EN 13286-7");
  }
}

}  // namespace

Protocol BestMatchingProtocol(LabRecords* records) {
  Protocol best;
  LabRecords best_records;
  int best_dev = -1;
  // Only the T 307 tables: the NCHRP 1-28A ones are to be checked against the standard
  // (data/protocols) and are used when asked for by name.
  for (const char* name : {"t307-base", "t307-subgrade"}) {
    Protocol p = BuiltInProtocol(name);
    LabRecords r = *records;
    AlignSequences(&r, p);
    const int dev = DeviationCount(Reduce(r, p));
    if (best_dev < 0 || dev < best_dev) {
      best = p;
      best_dev = dev;
      best_records = std::move(r);
    }
  }
  *records = std::move(best_records);
  return best;
}

LabOutcome RunLab(const std::string& records_path, const LabOptions& o) {
  LabOutcome out;
  LabRecords rec = ReadRecords(records_path, o.records);
  Protocol protocol;
  if (o.protocol == "auto") {
    protocol = BestMatchingProtocol(&rec);
  } else {
    protocol = LoadProtocol(o.protocol);
    AlignSequences(&rec, protocol);
  }
  Reduction red = Reduce(rec, protocol);
  red.flags.insert(red.flags.begin(), rec.flags.begin(), rec.flags.end());
  std::filesystem::create_directories(o.out_dir);
  const std::string unit(models::ToString(rec.unit));
  std::vector<std::string> notes = rec.notes;
  std::vector<const SequenceResult*> usable;
  if (rec.kind != RecordKind::kDemCycles) {
    usable = WriteReductionTables(records_path, o, protocol, unit, red, &out);
  }
  WriteCyclesTable(rec, o.out_dir, &out);
  std::vector<FitOutcome> fits;
  if (rec.kind != RecordKind::kDemCycles) {
    for (const models::ResilientModel m : o.models)
      fits.push_back(Fit(m, usable, rec.unit, rec.basis, o.force));
    out.attempted_fits = static_cast<int>(fits.size());
  }
  if (const std::string w = MagnitudeWarning(red); !w.empty()) {
    for (FitOutcome& f : fits) {
      if (f.entry) f.entry->warnings.push_back(w);
    }
    notes.push_back(w);
  }
  WriteMaterial(records_path, o, rec, red, fits, &out, &notes);
  if (o.plots) WritePlots(rec, red, fits, o.out_dir, &out, &notes);
  WriteSummary(records_path, o, rec, red, protocol, fits, notes, &out);
  Report(records_path, rec, red, protocol, usable.size(), fits, notes, &out);
  return out;
}

void RunLabCommand(const std::string& records_path, const LabOptions& o) {
  const LabOutcome r = RunLab(records_path, o);
  for (const auto& line : r.report) std::cout << line << '\n';
  std::cout << "wrote " << o.out_dir << " (" << r.written.size() << " files)\n";
  if (r.attempted_fits > 0 && r.accepted_fits == 0) {
    throw app::CommandError("every fit was refused (reasons above and in " + o.out_dir +
                                "/lab_summary.yaml): no material.yaml was written",
                            "--force keeps fits the identifiability guard refuses, with a warning");
  }
}

}  // namespace records
