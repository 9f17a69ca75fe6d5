// The files and the runs of `ratchet study convergence` (study_convergence.h), and the read-back
// that `ratchet simulate --tolerance --study DIR` uses.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "app/io/command_error.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/io/plot.h"
#include "app/io/yaml_reader.h"
#include "app/run/run_lock.h"
#include "app/formats/scene_file.h"
#include "app/run/stop_signals.h"
#include "app/study/convergence.h"
#include "app/sweep/sweep.h"
#include "models/numbers.h"

namespace app {

namespace fs = std::filesystem;

namespace {

using models::kNaN;

std::string F(double x) { return rio::FormatDouble(x); }

std::string Pct(double x) {
  if (!std::isfinite(x)) return "-";
  return models::FormatSignificant(100.0 * x, 2) + "%";
}

std::string Short(double x) { return models::FormatSignificant(x, 4); }

// The case of an entry, and that case's run directory in DIR.
std::string CaseDir(const std::string& dir, const ConvergenceCase& c) {
  return (fs::path(dir) / "members" / c.id).string();
}

std::string Curve(const LadderEntry& e) {
  return ToString(e.knob) + " (" + std::string(dem::ToString(e.integrator)) + ")";
}

void WritePlots(const ConvergencePlan& plan,
                const ConvergenceAnalysis& a,
                const Recommendation& rec,
                const std::string& dir) {
  // Curves in ladder order: one per knob and integrator (the replicas are a level, not a curve).
  std::vector<std::string> curves;
  for (const LadderEntry& e : plan.entries) {
    if (e.knob != Knob::kReplica &&
        std::find(curves.begin(), curves.end(), Curve(e)) == curves.end()) {
      curves.push_back(Curve(e));
    }
  }
  double t_min = std::numeric_limits<double>::infinity(), t_max = 0.0;
  for (const EntryResult& c : a.entries) {
    if (std::isfinite(c.wall_time_s) && c.wall_time_s > 0) {
      t_min = std::min(t_min, c.wall_time_s);
      t_max = std::max(t_max, c.wall_time_s);
    }
  }
  if (!(t_max > 0.0)) return;
  auto level = [&](const std::string& title, double y, rio::PlotSpec* spec) {
    if (std::isfinite(y) && y > 0) spec->series.push_back({title, {t_min, t_max}, {y, y}, "lines"});
  };
  // `error(entry)`: the y of an entry; `replica`: the statistical level drawn beside.
  auto plot = [&](const std::string& what, auto error, double replica, const std::string& png) {
    rio::PlotSpec spec;
    spec.title = plan.scene.name + ": " + what + " against run time";
    spec.x_label = "wall time [s]";
    spec.y_label = what;
    spec.log_x = spec.log_y = true;
    for (const std::string& curve : curves) {
      rio::PlotSeries s{curve, {}, {}, "linespoints"};
      for (std::size_t e = 0; e < plan.entries.size(); ++e) {
        if (plan.entries[e].knob == Knob::kReplica || Curve(plan.entries[e]) != curve) continue;
        const double y = error(e);
        const double x = a.entries[e].wall_time_s;
        if (std::isfinite(y) && y > 0 && std::isfinite(x) && x > 0) {
          s.x.push_back(x);
          s.y.push_back(y);
        }
      }
      if (!s.x.empty()) spec.series.push_back(s);
    }
    level("tolerance " + Pct(rec.tolerance), rec.tolerance, &spec);
    level("seed-to-seed spread (one run)", replica, &spec);
    rio::WritePlot(spec, (fs::path(dir) / png).string());
  };
  double replica_max = 0.0;
  for (const ResultSummary& s : a.results) {
    if (s.counted && std::isfinite(s.rel_replica_error)) {
      replica_max = std::max(replica_max, s.rel_replica_error);
    }
  }
  plot(
      "largest relative error of the counted results",
      [&](std::size_t e) { return a.max_error[e]; },
      replica_max,
      "convergence.png");
  for (std::size_t k = 0; k < a.results.size(); ++k) {
    if (!std::isfinite(a.results[k].base_value)) continue;
    plot(
        "relative error of " + a.results[k].result,
        [&](std::size_t e) { return a.rows[e * a.results.size() + k].rel_error; },
        a.results[k].rel_replica_error,
        "convergence_" + a.results[k].result + ".png");
  }
}

}  // namespace

std::string ConvergenceCsv(const ConvergencePlan& plan, const ConvergenceAnalysis& a) {
  std::string out = rio::CsvLine({std::begin(kConvergenceColumns), std::end(kConvergenceColumns)});
  out += "\n";
  for (const ConvergenceRow& row : a.rows) {
    const LadderEntry& e = plan.entries[row.entry];
    const ConvergenceCase& c = plan.cases[e.case_index()];
    const EntryResult& r = a.entries[row.entry];
    const ResultSummary& s = a.results[row.result];
    const double ref = std::abs(row.reference.value);
    const bool replica = e.knob == Knob::kReplica;
    std::string dominant = "statistical", note;
    if (!replica) {
      const double noise = std::hypot(r.stat_error[row.result], row.reference.stat_error) / ref;
      dominant = !std::isfinite(row.rel_error)          ? ""
                 : row.rel_error > kNoiseSigmas * noise ? "discretisation"
                                                        : "statistical";
      note = row.is_reference ? "this rung is the reference" : row.reference.why;
    }
    out += rio::CsvLine({ToString(e.knob),
                         std::string(dem::ToString(e.integrator)),
                         replica ? std::to_string(c.def.seed) : F(e.setting),
                         c.id,
                         std::to_string(e.cases.size()),
                         r.status,
                         F(CycleDt(c.def)),
                         F(CyclePeriod(c.def)),
                         std::to_string(c.def.sample.particles),
                         std::to_string(c.def.seed),
                         F(r.wall_time_s),
                         F(r.cost_s),
                         F(r.steps),
                         kConvergenceResults[row.result],
                         s.counted ? "1" : "0",
                         F(row.value),
                         F(r.stat_error[row.result]),
                         F(row.cycle_stderr),
                         F(row.reference.value),
                         F(row.reference.stat_error),
                         replica ? "replica_mean" : ToString(row.reference.kind),
                         F(row.reference.order),
                         F(row.rel_error),
                         F(row.rel_error_bound),
                         F(std::abs(row.cycle_stderr) / ref),
                         F(s.rel_replica_error),
                         dominant,
                         note}) +
           "\n";
  }
  return out;
}

std::string StudyYaml(const ConvergencePlan& plan, double tolerance) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "study" << YAML::Value << "convergence";
  e << YAML::Key << "scene" << YAML::Value << plan.scene.name;
  e << YAML::Key << "tolerance" << YAML::Value << F(tolerance);
  const ConvergenceLadders& l = plan.ladders;
  e << YAML::Key << "ladders" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "integrators" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (dem::IntegratorType k : l.integrators) e << std::string(dem::ToString(k));
  e << YAML::EndSeq;
  auto list = [&](const char* key, const std::vector<double>& v) {
    e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double x : v) e << F(x);
    e << YAML::EndSeq;
  };
  list("dt_fractions", l.dt_fractions);
  list("t0_factors", l.t0_factors);
  list("n_factors", l.n_factors);
  e << YAML::Key << "replicas" << YAML::Value << l.replicas;
  e << YAML::Key << "seeds_per_rung" << YAML::Value << l.seeds_per_rung;
  e << YAML::EndMap;
  e << YAML::Key << "results" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& r : l.results) e << r;
  e << YAML::EndSeq;
  e << YAML::Key << "cases" << YAML::Value << YAML::BeginSeq;
  for (const ConvergenceCase& c : plan.cases) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "id" << YAML::Value << c.id;
    e << YAML::Key << "integrator" << YAML::Value << std::string(dem::ToString(CycleIntegrator(c.def)));
    e << YAML::Key << "dt" << YAML::Value << F(CycleDt(c.def));
    e << YAML::Key << "t0" << YAML::Value << F(CyclePeriod(c.def));
    e << YAML::Key << "particles" << YAML::Value << c.def.sample.particles;
    e << YAML::Key << "seed" << YAML::Value << c.def.seed;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string RecommendationYaml(const ConvergencePlan& plan,
                               const ConvergenceAnalysis& a,
                               const Recommendation& r) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "scene" << YAML::Value << plan.scene.name;
  e << YAML::Key << "tolerance" << YAML::Value << F(r.tolerance);
  e << YAML::Key << "within_tolerance" << YAML::Value << r.within();
  e << YAML::Key << "estimated_error" << YAML::Value << F(r.estimated_error);
  e << YAML::Key << "error_bound" << YAML::Value << F(r.error_bound);
  auto knob = [&](const char* key, const KnobPick& p) {
    e << YAML::Key << key << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "found" << YAML::Value << p.found;
    if (p.any) {
      const LadderEntry& en = plan.entries[p.entry];
      const ConvergenceCase& c = plan.cases[en.case_index()];
      e << YAML::Key << "case" << YAML::Value << c.id;
      e << YAML::Key << "integrator" << YAML::Value << std::string(dem::ToString(CycleIntegrator(c.def)));
      e << YAML::Key << "setting" << YAML::Value << F(en.setting);
      e << YAML::Key << "dt" << YAML::Value << F(CycleDt(c.def));
      e << YAML::Key << "t0" << YAML::Value << F(CyclePeriod(c.def));
      e << YAML::Key << "particles" << YAML::Value << c.def.sample.particles;
      e << YAML::Key << "error" << YAML::Value << F(p.error);
      e << YAML::Key << "error_bound" << YAML::Value << F(p.bound);
      e << YAML::Key << "wall_time_s" << YAML::Value << F(a.entries[p.entry].wall_time_s);
      e << YAML::Key << "cost_s" << YAML::Value << F(a.entries[p.entry].cost_s);
    }
    e << YAML::EndMap;
  };
  knob("dt", r.dt);
  knob("t0", r.t0);
  knob("N", r.n);
  e << YAML::Key << "statistical" << YAML::Value << YAML::BeginMap;
  for (const ResultSummary& s : a.results) {
    e << YAML::Key << s.result << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "counted" << YAML::Value << s.counted;
    e << YAML::Key << "value" << YAML::Value << F(s.base_value);
    e << YAML::Key << "rel_cycle_error" << YAML::Value << F(s.rel_cycle_error);
    e << YAML::Key << "rel_replica_error" << YAML::Value << F(s.rel_replica_error);
    if (!s.note.empty()) e << YAML::Key << "note" << YAML::Value << s.note;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

namespace {

// The report's table: per rung, the relative error of every counted result and the bound.
void ErrorTable(const ConvergencePlan& plan, const ConvergenceAnalysis& a, std::ostream& o) {
  o << "relative error against each ladder's reference, +- " << kNoiseSigmas
    << " statistical errors (counted results; 'ref' the reference itself)\n";
  o << std::left << std::setw(13) << "ladder" << std::setw(18) << "case" << std::right
    << std::setw(9) << "dt [t_s]" << std::setw(9) << "t0 [t_s]" << std::setw(7) << "N"
    << std::setw(10) << "wall [s]" << std::setw(10) << "cost [s]";
  for (const ResultSummary& s : a.results) {
    if (s.counted) o << std::setw(14) << s.result;
  }
  o << std::setw(10) << "bound"
    << "\n";
  for (std::size_t e = 0; e < plan.entries.size(); ++e) {
    const LadderEntry& en = plan.entries[e];
    if (en.knob == Knob::kReplica) continue;
    const ConvergenceCase& c = plan.cases[en.case_index()];
    const EntryResult& res = a.entries[e];
    o << std::left << std::setw(13) << Curve(en) << std::setw(18) << c.id << std::right
      << std::setw(9) << Short(CycleDt(c.def)) << std::setw(9) << Short(CyclePeriod(c.def))
      << std::setw(7) << c.def.sample.particles << std::setw(10) << Short(res.wall_time_s)
      << std::setw(10) << Short(res.cost_s);
    if (res.status != "done") {
      o << "  " << res.status << "\n";
      continue;
    }
    for (std::size_t k = 0; k < a.results.size(); ++k) {
      const ConvergenceRow& row = a.rows[e * kNumResults + k];
      if (!a.results[k].counted) continue;
      std::string cell = "ref";
      if (!row.is_reference) {
        cell = Pct(row.rel_error);
        if (std::isfinite(row.rel_error_bound)) {
          cell.pop_back();
          cell += "+-" + Pct(row.rel_error_bound - row.rel_error);
        }
      }
      o << std::setw(14) << cell;
    }
    o << std::setw(10) << Pct(a.max_bound[e]) << "\n";
  }
}

}  // namespace

std::string ConvergenceReport(const ConvergencePlan& plan,
                              const ConvergenceAnalysis& a,
                              const Recommendation& r) {
  std::ostringstream o;
  ErrorTable(plan, a, o);
  o << "\nstatistical error of one run of the scene (relative):\n";
  o << std::left << std::setw(14) << "result" << std::right << std::setw(14) << "value"
    << std::setw(14) << "cycle-cycle" << std::setw(16) << "seed-to-seed"
    << "\n";
  double worst_spread = 0.0;
  std::string worst;
  for (const ResultSummary& s : a.results) {
    o << std::left << std::setw(14) << s.result << std::right << std::setw(14)
      << Short(s.base_value) << std::setw(14) << Pct(s.rel_cycle_error) << std::setw(16)
      << Pct(s.rel_replica_error) << (s.counted ? "" : "   not counted: " + s.note) << "\n";
    if (s.counted && std::isfinite(s.rel_replica_error) && s.rel_replica_error > worst_spread) {
      worst_spread = s.rel_replica_error;
      worst = s.result;
    }
  }
  o << "\ncheapest setting whose error bound is within " << Pct(r.tolerance) << ":\n";
  auto line = [&](const char* what, const KnobPick& p) {
    o << "  " << std::left << std::setw(4) << what << std::right;
    if (!p.any) {
      o << "no rung measured\n";
      return;
    }
    const LadderEntry& en = plan.entries[p.entry];
    const ConvergenceCase& c = plan.cases[en.case_index()];
    o << (p.found ? "" : "NOT WITHIN TOLERANCE; tightest: ") << c.id << " ("
      << std::string(dem::ToString(CycleIntegrator(c.def))) << ", dt " << Short(CycleDt(c.def)) << " t_s, t0 "
      << Short(CyclePeriod(c.def)) << " t_s, N " << c.def.sample.particles << "): error "
      << Pct(p.error) << ", bound " << Pct(p.bound) << ", " << Short(a.entries[p.entry].cost_s)
      << " s a run\n";
  };
  line("dt", r.dt);
  line("t0", r.t0);
  line("N", r.n);
  o << "  combined (sum): error " << Pct(r.estimated_error) << ", bound " << Pct(r.error_bound)
    << (r.within() ? "" : "  (some ladder has no rung within the tolerance)") << "\n";
  if (!r.within() && worst_spread > r.tolerance) {
    o << "  note: one run's seed-to-seed spread (" << Pct(worst_spread) << " for " << worst
      << ") exceeds the tolerance:\n"
         "  a single run is not that accurate at any dt or t0, and the N ladder cannot resolve\n"
         "  errors below it (--seeds-per-rung narrows it by sqrt(k); so do larger samples).\n";
  }
  return o.str();
}

namespace {

// Whether the study may run in DIR: a new directory, or the same study with --resume (the
// tolerance and the results that enter it may change on resume, as they change no run; the
// ladders and the scene may not). Throws CommandError otherwise.
void CheckStudyDir(const ConvergenceOptions& opt, const ConvergencePlan& plan,
                   const std::string& study_yaml, const std::string& scene_yaml) {
  const fs::path dir(opt.out_dir);
  const fs::path study_path = dir / "study.yaml", scene_path = dir / "scene.resolved.yaml";
  if (!fs::exists(study_path) && fs::exists(dir / "index.csv")) {
    throw CommandError(opt.out_dir + " holds a sweep that is not a convergence study",
                       "choose another --out directory");
  }
  if (!fs::exists(study_path)) return;
  if (!opt.resume) {
    throw CommandError(opt.out_dir + " holds a convergence study already",
                       "use --resume to continue it, or choose another --out directory");
  }
  ConvergencePlan prev = ReadConvergencePlan(opt.out_dir);
  prev.ladders.results = plan.ladders.results;
  if (StudyYaml(prev, opt.tolerance) != study_yaml ||
      rio::ReadWholeFile(scene_path.string()) != scene_yaml) {
    throw CommandError(opt.out_dir + ": the study differs from the one that ran there",
                       "compare the scene and the ladders with " + study_path.string() + " and " +
                           scene_path.string());
  }
}

// The cases as the members of a sweep, with the knobs as its axes.
SweepDef StudySweep(const biaxial::BiaxialDef& scene, const ConvergencePlan& plan,
                    const std::string& scene_yaml) {
  SweepDef sweep;
  sweep.name = "convergence-" + scene.name;
  sweep.base = scene.name;
  sweep.base_scene_yaml = scene_yaml;
  sweep.mode = SweepMode::kZip;
  const std::size_t last = LastCyclicStage(scene);
  for (const char* key : {"numerics.integrator", "numerics.dt", "sample.particles", "seed"}) {
    sweep.axes.push_back({key, {}, 0});
  }
  const std::string stage = "loading.stages[" + std::to_string(last) + "]";
  sweep.axes.push_back({stage + ".period", {}, 0});
  sweep.axes.push_back({stage + ".dt", {}, 0});
  sweep.axes.push_back({stage + ".integrator", {}, 0});  // the dt ladders' (AddDtLadder)
  for (const ConvergenceCase& c : plan.cases) {
    SweepMember m;
    m.id = c.id;
    m.values = {std::string(dem::ToString(c.def.numerics.integrator)),  // the compression's
                F(c.def.numerics.dt),
                std::to_string(c.def.sample.particles),
                std::to_string(c.def.seed),
                F(c.def.stages[last].period),
                F(c.def.StageDt(last)),
                std::string(dem::ToString(c.def.StageIntegrator(last)))};
    for (std::size_t k = 0; k < sweep.axes.size(); ++k) sweep.axes[k].values.push_back(m.values[k]);
    m.seed = c.def.seed;
    m.scene_yaml = ResolvedSceneYaml(c.def);
    if (c.refused.empty()) {
      m.def = c.def;
    } else {
      m.error = c.refused;
    }
    sweep.members.push_back(std::move(m));
  }
  return sweep;
}

// The analysis of the finished runs into DIR (convergence.csv, recommended.yaml, the plots) and
// the report on `out`.
void AnalyseAndReport(const ConvergenceOptions& opt, const SweepResult& sr,
                      ConvergenceOutcome* outcome, std::ostream* out) {
  const ConvergencePlan& plan = outcome->plan;
  const fs::path dir(opt.out_dir);
  std::vector<std::string> dirs, status;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    dirs.push_back(CaseDir(opt.out_dir, plan.cases[i]));
    status.push_back(sr.members[i].status);
  }
  outcome->analysis = AnalyseConvergence(plan, dirs, status);
  outcome->recommendation = Recommend(plan, outcome->analysis, opt.tolerance);
  rio::WriteFileAtomically((dir / "convergence.csv").string(),
                           ConvergenceCsv(plan, outcome->analysis));
  rio::WriteFileAtomically((dir / "recommended.yaml").string(),
                           RecommendationYaml(plan, outcome->analysis, outcome->recommendation));
  if (plan.scene.output.plots) {
    if (rio::GnuplotAvailable()) {
      WritePlots(plan, outcome->analysis, outcome->recommendation, opt.out_dir);
    } else if (out) {
      *out << "ratchet: warning: gnuplot not found; convergence.png not drawn\n";
    }
  }
  if (out) {
    *out << "\n" << ConvergenceReport(plan, outcome->analysis, outcome->recommendation);
    *out << "\nwrote " << (dir / "convergence.csv").string() << ", "
         << (dir / "recommended.yaml").string()
         << (plan.scene.output.plots ? ", " + (dir / "convergence.png").string() : "") << "\n";
  }
}

}  // namespace

ConvergenceOutcome RunConvergenceStudy(const biaxial::BiaxialDef& scene,
                                       const ConvergenceLadders& ladders,
                                       const ConvergenceOptions& opt,
                                       std::ostream* out) {
  if (!(opt.tolerance > 0.0 && std::isfinite(opt.tolerance))) {
    throw CommandError("study convergence: --tolerance must be > 0 (a relative error)");
  }
  ConvergenceOutcome outcome;
  outcome.plan = PlanConvergence(scene, ladders);
  const ConvergencePlan& plan = outcome.plan;
  const fs::path dir(opt.out_dir);
  fs::create_directories(dir);
  const DirLock lock(opt.out_dir);  // one process per study directory
  const std::string study_yaml = StudyYaml(plan, opt.tolerance);
  const std::string scene_yaml = ResolvedSceneYaml(scene);
  CheckStudyDir(opt, plan, study_yaml, scene_yaml);
  fs::create_directories(dir);
  rio::WriteFileAtomically((dir / "scene.resolved.yaml").string(), scene_yaml);
  rio::WriteFileAtomically((dir / "study.yaml").string(), study_yaml);

  const SweepDef sweep = StudySweep(scene, plan, scene_yaml);
  if (out) {
    *out << "ratchet study convergence: " << plan.cases.size() << " runs of scene '" << scene.name
         << "' into " << opt.out_dir << "\n";
  }
  SweepOptions so;
  so.out_dir = opt.out_dir;
  so.jobs = opt.jobs;
  so.resume = true;  // the study's own check above decided whether DIR may be used
  so.quiet = opt.quiet;
  so.handle_signals = opt.handle_signals;
  const SweepResult sr = RunSweep(sweep, so);
  if (sr.signal != 0) {
    throw CommandError(opt.out_dir + ": study interrupted by " + SignalName(sr.signal) +
                           "; the running cases wrote checkpoints",
                       "resume with the same command and --resume", 128 + sr.signal);
  }
  if (!sr.is_root) return outcome;
  AnalyseAndReport(opt, sr, &outcome, out);
  return outcome;
}

ConvergencePlan ReadConvergencePlan(const std::string& dir) {
  const std::string path = (fs::path(dir) / "study.yaml").string();
  if (!fs::exists(path)) {
    throw rio::InputError(path, "not a convergence study directory (no study.yaml)");
  }
  rio::YamlFile file = rio::YamlFile::Load(path);
  rio::YamlNode root = file.Root();
  if (root.Enum("study", "convergence", {"convergence"}) != "convergence") file.ThrowIfErrors();
  root.RequiredString("scene");
  root.Double("tolerance", 0.05, rio::Range::Positive());
  ConvergenceLadders l;
  rio::YamlNode ln = root.Required("ladders");
  l.integrators.clear();
  for (const rio::YamlNode& n : ln.Required("integrators").Items()) {
    const std::string s = n.AsString();
    if (const auto in = dem::IntegratorTypeFromString(s)) {
      l.integrators.push_back(*in);
    } else {
      std::string names;
      for (const std::string& name : dem::IntegratorTypeNames()) {
        names += (names.empty() ? "" : ", ") + name;
      }
      n.Error("'" + s + "' is not one of: " + names);
    }
  }
  l.dt_fractions = ln.Required("dt_fractions").AsDoubleList();
  l.t0_factors = ln.Required("t0_factors").AsDoubleList();
  l.n_factors = ln.Required("n_factors").AsDoubleList();
  l.replicas = static_cast<int>(ln.RequiredInt("replicas", rio::Range::AtLeast(2)));
  l.seeds_per_rung = static_cast<int>(ln.Int("seeds_per_rung", 1, rio::Range::AtLeast(1)));
  ln.Finish();
  l.results.clear();
  for (const rio::YamlNode& n : root.Required("results").Items()) l.results.push_back(n.AsString());
  root.Required("cases");  // written for the reader; the plan below is rebuilt from the scene
  root.Finish();
  file.ThrowIfErrors();
  for (const std::string& p : LadderProblems(l)) root.Error(p);
  file.ThrowIfErrors();

  return PlanConvergence(ReadScene((fs::path(dir) / "scene.resolved.yaml").string()), l);
}

StudyOnDisk ReadConvergenceStudy(const std::string& dir) {
  StudyOnDisk s;
  s.plan = ReadConvergencePlan(dir);

  // The status of every case from the sweep's index.
  const std::string index = (fs::path(dir) / "index.csv").string();
  const rio::CsvTable t = rio::ReadCsv(index);
  rio::DiagnosticList diags;
  rio::RequireColumns(t, {"id", "status"}, &diags);
  diags.ThrowIfAny();
  std::map<std::string, std::string> status;
  for (const auto& row : t.rows) {
    status[row[t.ColumnIndex("id")]] = row[t.ColumnIndex("status")];
  }
  std::vector<std::string> dirs, st;
  int unfinished = 0;
  for (const ConvergenceCase& c : s.plan.cases) {
    dirs.push_back(CaseDir(dir, c));
    const auto it = status.find(c.id);
    const std::string v = it == status.end() ? "pending" : it->second;
    if (v != "done" && v.rfind("failed", 0) != 0) ++unfinished;
    st.push_back(v);
  }
  if (unfinished > 0) {
    throw CommandError(dir + ": the convergence study has not finished (" +
                           std::to_string(unfinished) + " of " +
                           std::to_string(s.plan.cases.size()) + " runs pending)",
                       "continue it with: ratchet study convergence " + dir +
                           "/scene.resolved.yaml --out " + dir + " --resume");
  }
  s.analysis = AnalyseConvergence(s.plan, dirs, st);
  return s;
}

biaxial::BiaxialDef ApplyTolerance(const biaxial::BiaxialDef& scene,
                               const StudyOnDisk& study,
                               const std::string& study_dir,
                               double tol,
                               std::string* chosen) {
  if (!(tol > 0.0 && std::isfinite(tol))) {
    throw CommandError("--tolerance must be > 0 (a relative error)");
  }
  // The study applies if it studied the same physics: everything but what the study varies or
  // what does not change the mechanics (name, seed, cycle counts, particles, numerics, output).
  auto normalised = [](biaxial::BiaxialDef d, const biaxial::BiaxialDef& like) {
    d.name = like.name;
    d.seed = like.seed;
    d.sample.particles = like.sample.particles;
    d.numerics = like.numerics;
    d.output = like.output;
    for (std::size_t i = 0; i < d.stages.size() && i < like.stages.size(); ++i) {
      d.stages[i].cycles = like.stages[i].cycles;
      d.stages[i].dt = like.stages[i].dt;
    }
    return ResolvedSceneYaml(d);
  };
  const biaxial::BiaxialDef& studied = study.plan.scene;
  const std::string a = normalised(scene, studied), b = normalised(studied, studied);
  if (a != b) {
    std::istringstream sa(a), sb(b);
    std::string la, lb;
    while (std::getline(sa, la) && std::getline(sb, lb) && la == lb) {
    }
    throw CommandError(
        "the scene differs from the scene of the study in " + study_dir,
        "first difference: scene '" + la + "', study '" + lb + "' (" + study_dir +
            "/scene.resolved.yaml); a study applies to the same material, sample, walls and "
            "loading (only name, seed, cycle counts, particles, numerics and output may differ)");
  }
  const Recommendation r = Recommend(study.plan, study.analysis, tol);
  auto refuse = [&](const char* knob, const KnobPick& p) {
    std::string best = "no rung finished";
    if (p.any) {
      best = "the tightest rung, " + study.plan.cases[study.plan.entries[p.entry].case_index()].id +
             ", has an error of " + Pct(p.error) + " and a bound of " + Pct(p.bound);
    }
    std::string spread;
    for (const ResultSummary& s : study.analysis.results) {
      if (s.counted && s.rel_replica_error > tol) {
        spread = "; and one run's seed-to-seed spread of " + s.result + " is " +
                 Pct(s.rel_replica_error) + ", more than the tolerance at any dt or t0";
        break;
      }
    }
    throw CommandError(
        std::string("no ") + knob + " setting of the study in " + study_dir +
            " is within the tolerance " + Pct(tol),
        best + spread + "; loosen --tolerance or extend the study's " + knob + " ladder");
  };
  if (!r.dt.found) refuse("dt", r.dt);
  if (!r.t0.found) refuse("t0", r.t0);
  const LadderEntry& dt = study.plan.entries[r.dt.entry];
  const LadderEntry& t0 = study.plan.entries[r.t0.entry];
  biaxial::BiaxialDef d = scene;
  // The rung's numerics and the time step of every stage, as studied (the stages match: the
  // scene passed the comparison above).
  const biaxial::BiaxialDef& rung = study.plan.cases[dt.case_index()].def;
  d.numerics.integrator = rung.numerics.integrator;
  d.numerics.dt = rung.numerics.dt;
  for (std::size_t i = 0; i < d.stages.size() && i < rung.stages.size(); ++i) {
    d.stages[i].dt = rung.stages[i].dt;
    d.stages[i].integrator = rung.stages[i].integrator;
  }
  for (biaxial::StageDef& s : d.stages) {
    if (s.kind == biaxial::StageKind::kCyclic) s.period *= t0.setting;
  }
  if (chosen) {
    std::ostringstream o;
    o << "from " << study_dir << " at tolerance " << Pct(tol) << ": integrator "
      << std::string(dem::ToString(CycleIntegrator(d))) << ", dt " << Short(CycleDt(d))
      << " t_s in the cycles (" << Short(dt.setting) << " of the limit; error " << Pct(r.dt.error)
      << ", bound " << Pct(r.dt.bound) << "), t0 " << Short(CyclePeriod(d)) << " t_s (x"
      << Short(t0.setting) << "; error " << Pct(r.t0.error) << ", bound " << Pct(r.t0.bound)
      << "), estimated error " << Pct(r.dt.error + r.t0.error) << ", bound "
      << Pct(r.dt.bound + r.t0.bound);
    *chosen = o.str();
  }
  return d;
}

}  // namespace app
