#include "app/study/paper.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "app/io/command_error.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/io/plot.h"
#include "app/io/yaml_reader.h"
#include "app/calibrate/run_laws.h"
#include "app/run/summary.h"
#include "app/formats/scene_file.h"
#include "app/run/simulate.h"
#include "app/sweep/sweep.h"
#include "app/sweep/definition.h"
#include "models/numbers.h"

namespace app {

namespace {

namespace fs = std::filesystem;
using models::kNaN;

// Cost model of a run before any has run [CPU s per particle-step]: Gear-5, overlap-area law and
// friction at N = 400 on these 2-core machines, one run per core, beside other work: 1.7e-7
// measured with the scalar kernel (a 300-cycle fig7 run, 1226 s), 1.2e-7 with the AVX2 kernel
// (a 1000-cycle tangential-law member, 2802 s with three studies on the two cores),
// docs/reproduction.md. Rounded up, so that a budget is not overspent on a busy machine. (Before
// the ninth session 5e-7, which asked for 3-5 times the CPU-hours a sweep takes.)
constexpr double kSecondsPerParticleStep = 2e-7;
// A compression to equilibrium takes about this long [t_s] (the Fig. 7-15 scenes: 4000-6000).
constexpr double kCompressionTime = 6000.0;

// ---------------------------------------------------------------- the definition (laws.yaml)

struct LawDef {
  std::string name, figure, sweep, kind = "power", result, factor;
  double factor_min = 0.0, factor_max = 1e300, paper = 0.0, band = 0.0;
  std::vector<std::string> regimes;  // strain rate: regimes that count (default: ratcheting)
  bool magnitude = false;  // the verdict compares |value| with the paper (a sign in doubt)
  // strain rate: runs whose own trend is unresolved count when the group of runs is steady
  // (RunLawOptions::pool_trend, docs/reproduction.md); default on.
  bool pool_trend = true;
  // strain rate: the runs' regimes re-derived with this analysis.shakedown_rate [1/cycle]
  // (RunLawOptions::shakedown_rate); unset = the regimes the runs' summaries give.
  std::optional<double> shakedown_rate;
};

struct StudyDef {
  std::string dir;
  double max_stderr = 0.1;
  std::vector<LawDef> laws;
};

LawDef ReadLaw(const rio::YamlNode& n, const std::string& dir) {
  LawDef l;
  l.name = n.RequiredString("name");
  l.figure = n.RequiredString("figure");
  l.sweep = n.RequiredString("sweep");
  l.kind = n.Enum("kind", "power", {"power", "mean", "bu_gt_bl"});
  if (l.kind != "bu_gt_bl") {
    l.result = n.Enum("result", "", RunResultNames());
    l.factor = n.Enum("factor", "", RunFactorNames());
    if (!n.Has("result")) n.Error("missing required key 'result'");
    if (!n.Has("factor")) n.Error("missing required key 'factor'");
  }
  l.factor_min = n.Double("factor_min", l.factor_min, rio::Range::AtLeast(0.0));
  l.factor_max = n.Double("factor_max", l.factor_max, rio::Range::Positive());
  l.paper = n.RequiredDouble("paper");
  l.band = n.RequiredDouble("band", rio::Range::AtLeast(0.0));
  l.magnitude = n.Enum("compare", "value", {"value", "magnitude"}) == "magnitude";
  l.pool_trend = n.Bool("pool_trend", l.pool_trend);
  if (n.Has("shakedown_rate")) {
    l.shakedown_rate = n.Double("shakedown_rate", 0.0, rio::Range::AtLeast(0.0));
  }
  const rio::YamlNode reg = n.Child("regimes");
  if (reg.IsDefined()) {
    for (const rio::YamlNode& r : reg.Items()) {
      l.regimes.push_back(r.AsString());
    }
  }
  if (l.sweep != "all" && !fs::exists(fs::path(dir) / l.sweep)) {
    n.Error("sweep '" + l.sweep + "' is not a file of " + dir);
  }
  n.Finish();
  return l;
}

StudyDef ReadStudyDef(const std::string& dir) {
  StudyDef d;
  d.dir = dir;
  rio::YamlFile file = rio::YamlFile::Load((fs::path(dir) / "laws.yaml").string());
  rio::YamlNode root = file.Root();
  d.max_stderr = root.Double("max_stderr", d.max_stderr, rio::Range::Positive());
  for (const rio::YamlNode& n : root.Required("laws").Items()) d.laws.push_back(ReadLaw(n, dir));
  root.Finish();
  file.ThrowIfErrors();
  if (d.laws.empty()) throw rio::InputError(file.name(), "laws: the study has no law");
  return d;
}

// ---------------------------------------------------------------- runs

std::string Stem(const std::string& sweep_file) { return fs::path(sweep_file).stem().string(); }

// The finished run directories of a sweep of the study (DIR/<stem>/runs/members/*).
std::vector<std::string> FinishedRuns(const std::string& out_dir, const std::string& stem) {
  std::vector<std::string> dirs;
  const fs::path members = fs::path(out_dir) / stem / "runs" / "members";
  if (!fs::is_directory(members)) return dirs;
  for (const auto& e : fs::directory_iterator(members)) {
    if (fs::exists(e.path() / "summary.yaml") && !fs::exists(e.path() / "checkpoint.bin")) {
      dirs.push_back(e.path().string());
    }
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

}  // namespace

double CostPerParticleStep(const std::string& out_dir, int* runs) {
  std::vector<double> cost;
  if (fs::is_directory(out_dir)) {
    for (const auto& sweep : fs::directory_iterator(out_dir)) {
      if (!sweep.is_directory()) continue;
      for (const std::string& dir : FinishedRuns(out_dir, sweep.path().filename().string())) {
        try {
          const YAML::Node s = YAML::LoadFile((fs::path(dir) / "summary.yaml").string());
          const YAML::Node wall = SummaryNode(s, {"run", "wall_time_s"}),
                           steps = SummaryNode(s, {"run", "steps"}),
                           particles = SummaryNode(s, {"run", "particles"});
          if (!wall.IsScalar() || !steps.IsScalar() || !particles.IsScalar()) continue;
          const double c = wall.as<double>() / (steps.as<double>() * particles.as<double>());
          if (std::isfinite(c) && c > 0) cost.push_back(c);
        } catch (const YAML::Exception&) {
          continue;  // a summary the study cannot read says nothing of the cost
        }
      }
    }
  }
  *runs = static_cast<int>(cost.size());
  if (cost.size() < 3) {
    *runs = 0;
    return kSecondsPerParticleStep;
  }
  std::sort(cost.begin(), cost.end());
  const std::size_t m = cost.size() / 2;
  return cost.size() % 2 ? cost[m] : 0.5 * (cost[m - 1] + cost[m]);
}

namespace {

// Steps a member needs (a compression of about kCompressionTime, twice when prepared, and its
// cyclic stages).
double MemberSteps(const biaxial::BiaxialDef& d) {
  double steps = 0.0;
  for (std::size_t k = 0; k < d.stages.size(); ++k) {
    const biaxial::StageDef& s = d.stages[k];
    const double dt = d.StageDt(k);
    if (s.kind == biaxial::StageKind::kCompression) {
      steps += kCompressionTime / dt * (s.preparation.active() ? 2.0 : 1.0);
    } else if (s.kind == biaxial::StageKind::kCyclic) {
      steps += std::round(s.period / dt) * s.cycles;
    } else {
      steps += s.duration / dt;
    }
  }
  return steps;
}

struct SweepPlan {
  std::string file, stem;
  SweepDef def;
  bool prepare = false;               // the base scene's compression asks for a solid fraction
  double preparation_friction = 0.0;  // 0: the sweep's scenes are not prepared by the study
  std::string preparation_note;
  double estimate_s = 0.0;  // CPU seconds its unfinished members need
  double cost = 0.0;        // the CPU seconds per particle-step the estimate took
  int cost_runs = 0;        // the finished runs it was measured on (0: the fixed figure)
  std::string status;       // "done", "run", "not run: ..."
};

// Runs (or reads back) the compression-only run that finds the sweep's preparation friction.
double PrepareOnce(const biaxial::BiaxialDef& base, const fs::path& dir, bool quiet, std::string* note) {
  biaxial::BiaxialDef prep = base;
  prep.name = base.name + "-preparation";
  prep.stages = {base.stages.front()};
  prep.output.plots = false;
  SimulateOptions o;
  o.out_dir = dir.string();
  o.resume = true;
  o.quiet = quiet;
  const SimulateOutcome r = Simulate(prep, o);
  if (!r.completed) throw CommandError(dir.string() + ": the preparation run stopped");
  const YAML::Node s = YAML::LoadFile(r.summary_path);
  const YAML::Node mu = SummaryNode(s, {"preparation", "friction"});
  if (!mu.IsScalar()) {
    throw CommandError(r.summary_path + ": no preparation.friction: the search did not run");
  }
  const YAML::Node stages = SummaryNode(s, {"stages"});
  if (stages.IsSequence() && stages.size() > 0) *note = stages[0].as<std::string>();
  return mu.as<double>();
}

// The sweep as its file gives it, with the CPU time its unfinished members (and a preparation
// search not yet done) need.
SweepPlan PlanSweep(const std::string& file, const PaperStudyOptions& opt, double cost) {
  SweepPlan p;
  p.file = file;
  p.stem = Stem(file);
  p.def = ReadSweep(file);
  const biaxial::BiaxialDef base = ParseScene(p.def.base_scene_yaml, p.def.base);
  p.prepare = !base.stages.empty() && base.stages.front().kind == biaxial::StageKind::kCompression &&
              base.stages.front().preparation.solid_fraction > 0;
  if (p.prepare && !fs::exists(fs::path(opt.out_dir) / p.stem / "preparation" / "summary.yaml")) {
    const double trials = base.stages.front().preparation.max_trials + 1.0;
    p.estimate_s += trials * 2.0 * kCompressionTime / base.StageDt(0) * base.sample.particles *
                    cost;
  }
  for (const SweepMember& m : p.def.members) {
    const fs::path dir = fs::path(opt.out_dir) / p.stem / "runs" / "members" / m.id;
    if (!m.def || (fs::exists(dir / "summary.yaml") && !fs::exists(dir / "checkpoint.bin"))) {
      continue;
    }
    p.estimate_s += MemberSteps(*m.def) * m.def->sample.particles * cost;
  }
  return p;
}

// Finds the sweep's preparation friction once (a compression-only run) and gives it to every
// member: loading.stages[0].preparation becomes {friction: mu_p}.
void PrepareSweep(const PaperStudyOptions& opt, SweepPlan* p) {
  if (!p->prepare) return;
  const biaxial::BiaxialDef base = ParseScene(p->def.base_scene_yaml, p->def.base);
  const fs::path dir = fs::path(opt.out_dir) / p->stem / "preparation";
  if (!opt.quiet) std::cerr << "ratchet study paper: " << p->stem << ": preparation\n";
  p->preparation_friction = PrepareOnce(base, dir, opt.quiet, &p->preparation_note);
  YAML::Node y = YAML::LoadFile(p->file);
  YAML::Node prep(YAML::NodeType::Map);
  prep["friction"] = rio::FormatDouble(p->preparation_friction);
  y["overrides"]["loading.stages[0].preparation"] = prep;
  YAML::Emitter e;
  e << y;
  p->def = ParseSweep(e.c_str(), p->stem, fs::path(p->file).parent_path().string());
}

// ---------------------------------------------------------------- fitting the laws

double SummaryNumber(const YAML::Node& root, std::initializer_list<const char*> path) {
  YAML::Node n = SummaryNode(root, path);
  if (n.IsMap()) n.reset(n["value"]);
  if (!n.IsDefined() || !n.IsScalar()) return kNaN;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return kNaN;
  }
}

std::string CyclesSpan(const std::vector<std::string>& dirs) {
  int lo = std::numeric_limits<int>::max(), hi = 0;
  for (const std::string& d : dirs) {
    const YAML::Node s = YAML::LoadFile((fs::path(d) / "summary.yaml").string());
    const double c = SummaryNumber(s, {"run", "cycles"});
    if (!std::isfinite(c)) continue;
    lo = std::min(lo, static_cast<int>(c));
    hi = std::max(hi, static_cast<int>(c));
  }
  if (hi == 0) return "";
  return lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi);
}

std::string Num(double x) { return models::FormatSignificant(x, 4); }

void Verdict(const StudyDef& def, bool magnitude, LawOutcome* o) {
  const double diff = std::fabs((magnitude ? std::fabs(o->value) : o->value) - o->paper_value);
  const bool precise = std::isfinite(o->stderr_) && o->stderr_ <= def.max_stderr;
  if (!std::isfinite(o->value)) {
    o->verdict = "unresolved";
  } else if (precise && diff <= o->paper_band) {
    o->verdict = "within";
  } else if (precise && diff > o->paper_band + 2.0 * o->stderr_) {
    o->verdict = "outside";
  } else {
    o->verdict = "unresolved";
  }
  if (std::isfinite(o->stderr_) && o->stderr_ > def.max_stderr && o->runs >= 3) {
    const double need = std::ceil(o->runs * (o->stderr_ / def.max_stderr) * (o->stderr_ / def.max_stderr));
    o->notes.push_back("standard error " + Num(o->stderr_) + " > " + Num(def.max_stderr) +
                       ": about " + Num(need) + " runs of this kind would be needed (" +
                       std::to_string(o->runs) + " now), if the scatter stays as it is");
  }
}

// A power law: the exponent.
LawOutcome FitPowerLawOutcome(const LawDef& l, const std::vector<std::string>& dirs,
                              RunLawFit* fit_out) {
  LawOutcome o;
  RunLawOptions opt;
  if (!l.regimes.empty()) opt.regimes = {l.regimes.begin(), l.regimes.end()};
  opt.factor_min = l.factor_min;
  opt.factor_max = l.factor_max;
  opt.pool_trend = l.pool_trend;
  opt.shakedown_rate = l.shakedown_rate;
  const RunLawFit fit = FitRunLaw(dirs, *RunResultFromString(l.result),
                                  *RunFactorFromString(l.factor), opt);
  o.runs = static_cast<int>(fit.used.size());
  o.value = fit.fit ? fit.fit->parameters[1] : kNaN;
  o.stderr_ = fit.fit ? fit.fit->standard_errors[1] : kNaN;
  if (!fit.fit) o.notes.push_back("not fitted: " + fit.refusal);
  if (fit.pooled) {
    o.notes.push_back(Describe(*fit.pooled) + (fit.pooled->steady
                                                   ? ": the undetermined runs count"
                                                   : ": the undetermined runs are left out"));
  }
  if (!fit.reclassified.empty()) {
    o.notes.push_back(std::to_string(fit.reclassified.size()) + " run" +
                      (fit.reclassified.size() == 1 ? "" : "s") +
                      " with the regime re-derived at shakedown_rate " +
                      Num(*l.shakedown_rate) + " (" + fit.reclassified.front() +
                      (fit.reclassified.size() > 1 ? "; ..." : "") + ")");
  }
  std::map<std::string, int> regimes;
  for (const std::string& w : fit.left_out) {
    const auto at = w.find("regime ");
    if (at != std::string::npos) ++regimes[w.substr(at + 7, w.find(' ', at + 7) - at - 7)];
  }
  for (const auto& [regime, count] : regimes) {
    o.notes.push_back(std::to_string(count) + " run" + (count == 1 ? "" : "s") + " left out as " +
                      regime + (regime == "decaying" ? " (the rate still falls: longer runs)" : ""));
  }
  if (fit.left_out.size() > 0 && regimes.empty()) {
    o.notes.push_back(std::to_string(fit.left_out.size()) + " runs left out (" +
                      fit.left_out.front() + (fit.left_out.size() > 1 ? ", ..." : "") + ")");
  }
  std::vector<std::string> used;
  for (const RunLawPoint& p : fit.used) used.push_back(p.dir);
  o.cycles = CyclesSpan(used);
  *fit_out = fit;
  return o;
}

// A mean of a result over the runs in the factor range.
LawOutcome MeanOutcome(const LawDef& l, const std::vector<std::string>& dirs) {
  LawOutcome o;
  const std::string rkey = ResultKey(*RunResultFromString(l.result));
  const std::string fkey = FactorKey(*RunFactorFromString(l.factor));
  std::vector<double> v;
  std::vector<std::string> used;
  for (const std::string& d : dirs) {
    const YAML::Node s = YAML::LoadFile((fs::path(d) / "summary.yaml").string());
    const auto split = [](const std::string& k) { return std::pair(k.substr(0, k.find('.')), k.substr(k.find('.') + 1)); };
    const auto [rs, rk] = split(rkey);
    const auto [fs_, fk] = split(fkey);
    const double x = SummaryNumber(s, {fs_.c_str(), fk.c_str()});
    const double y = SummaryNumber(s, {rs.c_str(), rk.c_str()});
    if (!std::isfinite(x) || !std::isfinite(y) || x < l.factor_min || x > l.factor_max) continue;
    v.push_back(y);
    used.push_back(d);
  }
  o.runs = static_cast<int>(v.size());
  o.value = o.stderr_ = kNaN;
  if (v.size() >= 2) {
    double m = 0.0, ss = 0.0;
    for (double y : v) m += y / static_cast<double>(v.size());
    for (double y : v) ss += (y - m) * (y - m);
    o.value = m;
    o.stderr_ = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  } else {
    o.notes.push_back("fewer than 2 runs in the range");
  }
  o.cycles = CyclesSpan(used);
  return o;
}

// The fraction of ratcheting runs with B_U > B_L (Sec. V).
LawOutcome BuGtBlOutcome(const std::vector<std::string>& dirs) {
  LawOutcome o;
  int yes = 0;
  std::vector<std::string> used;
  for (const std::string& d : dirs) {
    const YAML::Node s = YAML::LoadFile((fs::path(d) / "summary.yaml").string());
    const YAML::Node regime = SummaryNode(s, {"permanent", "regime"});
    if (!regime.IsScalar() || regime.Scalar() != "ratcheting") continue;
    const double bl = SummaryNumber(s, {"hysteresis", "B_L"}), bu = SummaryNumber(s, {"hysteresis", "B_U"});
    if (!std::isfinite(bl) || !std::isfinite(bu)) continue;
    used.push_back(d);
    yes += bu > bl ? 1 : 0;
  }
  o.runs = static_cast<int>(used.size());
  o.value = o.runs ? static_cast<double>(yes) / o.runs : kNaN;
  o.stderr_ = o.runs ? std::sqrt(o.value * (1.0 - o.value) / o.runs) : kNaN;
  o.cycles = CyclesSpan(used);
  return o;
}

// ---------------------------------------------------------------- outputs

void PlotFigure(const std::string& figure, const std::vector<const LawDef*>& laws,
                const std::vector<RunLawFit>& fits, const std::string& png) {
  rio::PlotSpec spec;
  spec.title = "Fig. " + figure + ": ratchet runs (points, run standard errors), fit (line), paper (dashed)";
  spec.log_x = spec.log_y = true;
  spec.x_margin = 0.03;  // a ladder's end points sit on decades, where the axis would end
  spec.key_below = true;  // six entries at the top left would cover the low-pressure points
  for (std::size_t k = 0; k < laws.size() && k < 2; ++k) {
    const RunLawFit& f = fits[k];
    if (f.used.empty()) continue;
    const bool right = k == 1;
    // The result's word in the key and its axis label (strain_rate would set "r" as a subscript).
    const auto [word, axis] = RunNamePlotLabel(laws[k]->result);
    rio::PlotSeries pts{word + " (runs)", {}, {}, "yerrorbars", right};
    std::vector<double> yerr;
    double lo = 1e300, hi = 0.0, mean_ln = 0.0;
    for (const RunLawPoint& p : f.used) {
      pts.x.push_back(p.factor);
      pts.y.push_back(p.value);
      yerr.push_back(p.stderr_);
      lo = std::min(lo, p.factor);
      hi = std::max(hi, p.factor);
      mean_ln += (std::log(p.value) - laws[k]->paper * std::log(p.factor)) / f.used.size();
    }
    rio::PlotSeries ours{word + " fit", {}, {}, "lines", right};
    rio::PlotSeries paper{word + " paper: exponent " + Num(laws[k]->paper), {}, {},
                          "lines dashtype 2", right};
    for (int i = 0; i <= 20 && hi > 0; ++i) {
      const double x = lo * std::pow(hi / lo, i / 20.0);
      if (f.fit) {
        ours.x.push_back(x);
        ours.y.push_back(f.fit->parameters[0] * std::pow(x, f.fit->parameters[1]));
      }
      paper.x.push_back(x);
      paper.y.push_back(std::exp(mean_ln) * std::pow(x, laws[k]->paper));
    }
    spec.x_label = RunNamePlotLabel(laws[k]->factor).second;
    (right ? spec.y2_label : spec.y_label) = axis;
    spec.y_errors.resize(spec.series.size());
    spec.y_errors.push_back(yerr);
    spec.series.push_back(pts);
    spec.series.push_back(ours);
    spec.series.push_back(paper);
  }
  if (spec.series.empty() || !rio::GnuplotAvailable()) return;
  try {
    rio::WritePlot(spec, png);
  } catch (const std::exception& e) {
    std::cerr << "ratchet: warning: " << e.what() << '\n';
  }
}

std::string ReproductionCsv(const std::vector<LawOutcome>& laws) {
  std::string out = rio::CsvLine({"law", "paper_value", "paper_band", "value", "stderr", "runs",
                                  "cycles", "verdict"}) + "\n";
  for (const LawOutcome& o : laws) {
    out += rio::CsvLine({o.law, rio::FormatDouble(o.paper_value), rio::FormatDouble(o.paper_band),
                         std::isfinite(o.value) ? rio::FormatDouble(o.value) : "",
                         std::isfinite(o.stderr_) ? rio::FormatDouble(o.stderr_) : "",
                         std::to_string(o.runs), o.cycles, o.verdict}) +
           "\n";
  }
  return out;
}

std::string ReportMd(const PaperStudyOptions& opt, const std::vector<SweepPlan>& plans,
                     const std::vector<LawOutcome>& laws) {
  std::ostringstream r;
  r << "# ratchet study paper: report\n\n";
  r << "Definition: `" << opt.definition_dir << "` (laws.yaml and one sweep file per figure). "
    << "Budget: " << opt.budget_cpu_hours << " CPU-hours for runs not yet done.\n\n";
  r << "| law | paper | band | value | stderr | runs | cycles | verdict |\n|---|---|---|---|---|---|---|---|\n";
  for (const LawOutcome& o : laws) {
    r << "| " << o.law << " | " << Num(o.paper_value) << " | " << Num(o.paper_band) << " | "
      << (std::isfinite(o.value) ? Num(o.value) : "–") << " | "
      << (std::isfinite(o.stderr_) ? Num(o.stderr_) : "–") << " | " << o.runs << " | "
      << o.cycles << " | " << o.verdict << " |\n";
  }
  r << "\n## Notes per law\n\n";
  for (const LawOutcome& o : laws) {
    if (o.notes.empty()) continue;
    r << "* **" << o.law << "** (Fig. " << o.figure << "): ";
    for (std::size_t i = 0; i < o.notes.size(); ++i) r << (i ? "; " : "") << o.notes[i];
    r << ".\n";
  }
  r << "\n## Sweeps\n\n| sweep | members | status | preparation friction | estimated CPU-hours left |\n|---|---|---|---|---|\n";
  for (const SweepPlan& p : plans) {
    r << "| " << p.stem << " | " << p.def.members.size() << " | " << p.status << " | "
      << (p.preparation_friction > 0 ? Num(p.preparation_friction) : "–") << " | "
      << Num(p.estimate_s / 3600.0) << " |\n";
  }
  if (!plans.empty()) {
    r << "\nEstimates at " << Num(plans.front().cost) << " CPU s per particle-step: "
      << (plans.front().cost_runs > 0
              ? "the median over the " + std::to_string(plans.front().cost_runs) +
                    " runs finished in this directory before this invocation"
              : std::string("a fixed figure (fewer than 3 runs finished in this directory)"))
      << ".\n";
  }
  for (const SweepPlan& p : plans) {
    if (!p.preparation_note.empty()) r << "\n* " << p.stem << " preparation: " << p.preparation_note << "\n";
  }
  return r.str();
}

void CheckOutDir(const PaperStudyOptions& opt) {
  const fs::path marker = fs::path(opt.out_dir) / "study.yaml";
  if (fs::exists(marker)) {
    const YAML::Node s = YAML::LoadFile(marker.string());
    if (!s["study"].IsDefined() || s["study"].as<std::string>() != "paper") {
      throw CommandError(opt.out_dir + " holds another study", "choose another --out directory");
    }
    if (!opt.resume) {
      throw CommandError(opt.out_dir + " holds a paper study already",
                         "use --resume to continue it, or choose another --out directory");
    }
  } else if (fs::exists(opt.out_dir) && !fs::is_empty(opt.out_dir)) {
    throw CommandError(opt.out_dir + " is not empty and holds no paper study",
                       "choose another --out directory");
  }
}

}  // namespace

std::string DefaultPaperStudyDefinition() { return std::string(RATCHET_SOURCE_DIR) + "/data/sweeps/paper"; }

namespace {

// The law fits to draw, by figure.
using FitsByFigure = std::map<std::string, std::vector<std::pair<const LawDef*, RunLawFit>>>;

// The sweeps the selected laws use, in laws.yaml order.
std::vector<std::string> SweepFiles(const std::vector<const LawDef*>& laws,
                                    const PaperStudyOptions& opt) {
  std::vector<std::string> files;
  for (const LawDef* l : laws) {
    if (l->sweep == "all") continue;
    const std::string f = (fs::path(opt.definition_dir) / l->sweep).string();
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  }
  return files;
}

// Runs every sweep whose runs not yet done fit in what is left of --budget.
std::vector<SweepPlan> RunSweeps(const std::vector<std::string>& files,
                                 const PaperStudyOptions& opt) {
  std::vector<SweepPlan> plans;
  double budget_s = opt.budget_cpu_hours * 3600.0;
  int measured = 0;
  const double cost = CostPerParticleStep(opt.out_dir, &measured);
  for (const std::string& f : files) {
    SweepPlan p = PlanSweep(f, opt, cost);
    p.cost = cost;
    p.cost_runs = measured;
    if (p.estimate_s == 0.0) {
      p.status = "done";
    } else if (p.estimate_s > budget_s) {
      p.status = "not run: needs about " + Num(p.estimate_s / 3600.0) + " CPU-hours, " +
                 Num(budget_s / 3600.0) + " left of --budget";
    } else {
      PrepareSweep(opt, &p);
      SweepOptions so;
      so.out_dir = (fs::path(opt.out_dir) / p.stem / "runs").string();
      so.jobs = opt.jobs;
      so.resume = true;  // the study owns its sweep directories (checked above)
      so.quiet = opt.quiet;
      if (!opt.quiet) {
        std::cerr << "ratchet study paper: " << p.stem << ": " << p.def.members.size()
                  << " runs\n";
      }
      const SweepResult res = RunSweep(p.def, so);
      budget_s -= p.estimate_s;
      p.status = res.failed.empty() ? "done" : std::to_string(res.failed.size()) + " failed";
      if (res.failed.empty()) p.estimate_s = 0.0;  // the report's "left" is after the runs
    }
    plans.push_back(p);
  }
  return plans;
}

// One law against the finished runs of its sweep (or of all the sweeps), with its verdict; a
// power law's fit is kept in `by_figure` for the plot.
LawOutcome LawResult(const StudyDef& def, const LawDef& l, const std::vector<std::string>& files,
                     const PaperStudyOptions& opt, FitsByFigure* by_figure) {
  std::vector<std::string> dirs;
  for (const std::string& f : files) {
    if (l.sweep == "all" || Stem(f) == Stem(l.sweep)) {
      const std::vector<std::string> d = FinishedRuns(opt.out_dir, Stem(f));
      dirs.insert(dirs.end(), d.begin(), d.end());
    }
  }
  LawOutcome o;
  RunLawFit fit;
  if (l.kind == "power") {
    o = FitPowerLawOutcome(l, dirs, &fit);
    (*by_figure)[l.figure].push_back({&l, fit});
  } else if (l.kind == "mean") {
    o = MeanOutcome(l, dirs);
  } else {
    o = BuGtBlOutcome(dirs);
  }
  o.law = l.name;
  o.figure = l.figure;
  o.paper_value = l.paper;
  o.paper_band = l.band;
  if (l.kind == "bu_gt_bl") {
    o.verdict = o.runs < 3 ? "unresolved" : o.value >= 1.0 ? "within" : "outside";
  } else {
    Verdict(def, l.magnitude, &o);
    if (l.magnitude) o.notes.push_back("compared in magnitude: |value| against the paper");
  }
  return o;
}

void PlotFigures(const FitsByFigure& by_figure, const PaperStudyOptions& opt) {
  for (const auto& [figure, entries] : by_figure) {
    std::vector<const LawDef*> ls;
    std::vector<RunLawFit> fs_;
    for (const auto& [l, f] : entries) {
      ls.push_back(l);
      fs_.push_back(f);
    }
    PlotFigure(figure, ls, fs_, (fs::path(opt.out_dir) / ("fig" + figure + ".png")).string());
  }
}

}  // namespace

PaperStudyResult RunPaperStudy(const PaperStudyOptions& given) {
  PaperStudyOptions opt = given;
  if (opt.definition_dir.empty()) opt.definition_dir = DefaultPaperStudyDefinition();
  const StudyDef def = ReadStudyDef(opt.definition_dir);
  std::vector<const LawDef*> laws;
  for (const LawDef& l : def.laws) {
    if (opt.figures.empty() || opt.figures.count(l.figure)) laws.push_back(&l);
  }
  if (laws.empty()) throw CommandError("--figures selects no law of " + opt.definition_dir + "/laws.yaml");
  CheckOutDir(opt);
  fs::create_directories(opt.out_dir);
  {
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "study" << YAML::Value << "paper" << YAML::Key
      << "definition" << YAML::Value << opt.definition_dir << YAML::EndMap;
    rio::WriteFileAtomically((fs::path(opt.out_dir) / "study.yaml").string(), std::string(e.c_str()) + "\n");
  }
  const std::vector<std::string> files = SweepFiles(laws, opt);
  const std::vector<SweepPlan> plans = RunSweeps(files, opt);
  PaperStudyResult result;
  FitsByFigure by_figure;
  for (const LawDef* l : laws) result.laws.push_back(LawResult(def, *l, files, opt, &by_figure));
  PlotFigures(by_figure, opt);
  result.reproduction_csv = (fs::path(opt.out_dir) / "reproduction.csv").string();
  result.report_md = (fs::path(opt.out_dir) / "report.md").string();
  rio::WriteFileAtomically(result.reproduction_csv, ReproductionCsv(result.laws));
  rio::WriteFileAtomically(result.report_md, ReportMd(opt, plans, result.laws));
  return result;
}

void RunAndReportPaperStudy(const PaperStudyOptions& options, std::ostream& out) {
  const PaperStudyResult r = RunPaperStudy(options);
  for (const LawOutcome& o : r.laws) {
    out << o.law << ": " << o.verdict << " (value " << o.value << " +- " << o.stderr_ << ", paper "
        << o.paper_value << " +- " << o.paper_band << ", " << o.runs << " runs)\n";
  }
  out << "wrote " << r.reproduction_csv << ", " << r.report_md << '\n';
}

}  // namespace app
