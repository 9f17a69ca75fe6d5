// The plan, the analysis and the recommendation of `ratchet study convergence`
// (study_convergence.h); the files and the runs are in study_convergence_io.cc.
#include "app/study_convergence.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "app/commands.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/scene_yaml.h"
#include "app/study_stability.h"
#include "dem/lab/cycle_analysis.h"

namespace app {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Setting(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool HasRepeats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

bool HasCyclicStage(const lab::BiaxialDef& d) {
  return std::any_of(d.stages.begin(), d.stages.end(),
                     [](const lab::StageDef& s) { return s.kind == lab::StageKind::kCyclic; });
}

// The loading period that t0 refers to: the last cyclic stage's (the one summary.yaml analyses).
double LastPeriod(const lab::BiaxialDef& d) {
  for (auto it = d.stages.rbegin(); it != d.stages.rend(); ++it) {
    if (it->kind == lab::StageKind::kCyclic) return it->period;
  }
  return kNaN;
}

// summary.yaml figure at `path`: a {value, stderr} map gives both, a number gives its value.
void Figure(const YAML::Node& root,
            std::initializer_list<const char*> path,
            double* value,
            double* stderr_) {
  YAML::Node n = root;
  for (const char* key : path) {
    if (!n.IsMap()) return;
    n.reset(n[key]);
    if (!n.IsDefined()) return;
  }
  auto num = [](const YAML::Node& x) {
    if (!x.IsDefined() || !x.IsScalar()) return kNaN;
    try {
      return x.as<double>();
    } catch (const YAML::Exception&) {
      return kNaN;  // "nan" as summary.yaml writes it
    }
  };
  if (n.IsMap()) {
    *value = num(n["value"]);
    if (stderr_) *stderr_ = num(n["stderr"]);
  } else {
    *value = num(n);
  }
}

}  // namespace

std::string ToString(Knob k) {
  switch (k) {
    case Knob::kDt: return "dt";
    case Knob::kT0: return "t0";
    case Knob::kN: return "N";
    case Knob::kReplica: return "replica";
  }
  return "dt";
}

ConvergenceLadders ConvergenceLadders::Quick() {
  ConvergenceLadders l;
  l.dt_fractions = {0.8, 0.4, 0.2};
  l.t0_factors = {0.5, 1.0, 2.0};
  l.n_factors = {0.5, 1.0, 2.0};
  l.replicas = 3;
  return l;
}

std::vector<std::string> LadderProblems(const ConvergenceLadders& l) {
  std::vector<std::string> p;
  if (l.integrators.empty()) p.push_back("no integrator to study");
  if (l.dt_fractions.empty()) p.push_back("the dt ladder is empty");
  for (double f : l.dt_fractions) {
    if (!(f > 0.0 && f <= 1.0)) {
      p.push_back("dt fraction " + Setting(f) + " is not in (0, 1] (of the stability limit)");
    }
  }
  for (double f : l.t0_factors) {
    if (!(f > 0.0 && std::isfinite(f))) p.push_back("t0 factor " + Setting(f) + " is not > 0");
  }
  for (double f : l.n_factors) {
    if (!(f > 0.0 && std::isfinite(f))) p.push_back("N factor " + Setting(f) + " is not > 0");
  }
  if (HasRepeats(l.dt_fractions)) p.push_back("the dt ladder repeats a value");
  if (HasRepeats(l.t0_factors)) p.push_back("the t0 ladder repeats a value");
  if (HasRepeats(l.n_factors)) p.push_back("the N ladder repeats a value");
  if (l.replicas < 2) p.push_back("replicas must be >= 2 (for a replica-to-replica spread)");
  if (l.results.empty()) p.push_back("no result to measure");
  for (const std::string& r : l.results) {
    if (std::find(kConvergenceResults.begin(), kConvergenceResults.end(), r) ==
        kConvergenceResults.end()) {
      p.push_back("unknown result '" + r + "' (one of M_R, zeta, B_L, B_U, A_H_fit, strain_rate)");
    }
  }
  return p;
}

ConvergencePlan PlanConvergence(const lab::BiaxialDef& scene, const ConvergenceLadders& ladders) {
  if (!HasCyclicStage(scene)) {
    throw CommandError("study convergence: scene '" + scene.name + "' has no cyclic stage",
                       "the results (M_R, zeta, B_L, B_U, A_H, strain rate) come from cycles");
  }
  if (const auto p = LadderProblems(ladders); !p.empty()) {
    std::string details;
    for (const std::string& s : p) details += (details.empty() ? "" : "; ") + s;
    throw CommandError("study convergence: bad ladders", details);
  }
  ConvergencePlan plan;
  plan.scene = scene;
  plan.ladders = ladders;
  const double t0 = LastPeriod(scene);

  // A case per distinct definition: a rung that equals the scene, or an earlier rung, shares
  // its run (a Verlet scene's dt is on the Verlet dt ladder, say).
  auto add_case = [&](const std::string& id, lab::BiaxialDef def) {
    for (std::size_t i = 0; i < plan.cases.size(); ++i) {
      lab::BiaxialDef same = def;
      same.name = plan.cases[i].def.name;
      if (ResolvedSceneYaml(same) == ResolvedSceneYaml(plan.cases[i].def)) return i;
    }
    if (id != "base") def.name = scene.name + "/" + id;
    ConvergenceCase c{id, def, ""};
    const std::vector<std::string> problems = def.Validate();
    for (const std::string& s : problems) c.refused += (c.refused.empty() ? "" : "; ") + s;
    plan.cases.push_back(std::move(c));
    return plan.cases.size() - 1;
  };
  const std::size_t base = add_case("base", scene);
  auto entry = [&](Knob k, lab::IntegratorKind in, double setting, double h, std::size_t ci) {
    plan.entries.push_back({k, in, setting, h, ci});
  };

  for (lab::IntegratorKind in : ladders.integrators) {
    lab::BiaxialDef d = scene;
    d.numerics.integrator = in;
    const double limit = ValidateDtLimit(d);  // [t_s]
    for (double f : ladders.dt_fractions) {
      d.numerics.dt = f * limit;
      entry(Knob::kDt, in, f, d.numerics.dt,
            add_case("dt-" + lab::ToString(in) + "-" + Setting(f), d));
    }
  }
  const lab::IntegratorKind in0 = scene.numerics.integrator;
  for (double f : ladders.t0_factors) {
    if (f == 1.0) {
      entry(Knob::kT0, in0, f, 1.0 / t0, base);
      continue;
    }
    lab::BiaxialDef d = scene;
    for (lab::StageDef& s : d.stages) {
      if (s.kind == lab::StageKind::kCyclic) s.period *= f;
    }
    entry(Knob::kT0, in0, f, 1.0 / (f * t0), add_case("t0-x" + Setting(f), d));
  }
  for (double f : ladders.n_factors) {
    const int n = std::max(2, static_cast<int>(std::lround(f * scene.sample.particles)));
    if (n == scene.sample.particles) {
      entry(Knob::kN, in0, f, 1.0 / n, base);
      continue;
    }
    lab::BiaxialDef d = scene;
    d.sample.particles = n;
    entry(Knob::kN, in0, f, 1.0 / n, add_case("N-x" + Setting(f), d));
  }
  for (int k = 0; k < ladders.replicas; ++k) {
    const std::uint64_t seed = scene.seed + static_cast<std::uint64_t>(k);
    if (k == 0) {
      entry(Knob::kReplica, in0, static_cast<double>(seed), 0.0, base);
      continue;
    }
    lab::BiaxialDef d = scene;
    d.seed = seed;
    entry(Knob::kReplica, in0, static_cast<double>(seed), 0.0,
          add_case("seed-" + std::to_string(seed), d));
  }
  return plan;
}

CaseResult ReadCaseResult(const std::string& run_dir) {
  CaseResult r;
  r.status = "done";
  r.wall_time_s = r.steps = kNaN;
  r.value.fill(kNaN);
  r.cycle_stderr.fill(kNaN);
  const std::string path = (fs::path(run_dir) / "summary.yaml").string();
  YAML::Node s;
  try {
    s = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw rio::InputError(path, std::string("cannot read the run summary: ") + e.what());
  }
  Figure(s, {"run", "wall_time_s"}, &r.wall_time_s, nullptr);
  Figure(s, {"run", "steps"}, &r.steps, nullptr);
  if (s["permanent"].IsMap() && s["permanent"]["regime"].IsScalar()) {
    r.regime = s["permanent"]["regime"].Scalar();
  }
  Figure(s, {"resilient", "M_R"}, &r.value[0], &r.cycle_stderr[0]);
  Figure(s, {"resilient", "zeta"}, &r.value[1], &r.cycle_stderr[1]);
  Figure(s, {"hysteresis", "B_L"}, &r.value[2], nullptr);
  Figure(s, {"hysteresis", "B_U"}, &r.value[3], nullptr);
  Figure(s, {"hysteresis", "A_H_fit"}, &r.value[4], nullptr);
  Figure(s, {"permanent", "strain_rate"}, &r.value[5], &r.cycle_stderr[5]);

  // B_L, B_U, A_H_fit cycle to cycle: the standard error of the mean of the accepted cycles of
  // the steady window (the pooled fit's own stderr treats every sample as independent).
  const fs::path cycles = fs::path(run_dir) / "hysteresis_cycles.csv";
  if (std::isfinite(r.value[2]) && fs::exists(cycles)) {
    const rio::CsvTable t = rio::ReadCsv(cycles.string());
    const int in = t.ColumnIndex("in_window"), ok = t.ColumnIndex("accepted");
    const int cols[3] = {t.ColumnIndex("B_L"), t.ColumnIndex("B_U"), t.ColumnIndex("A_H_fit")};
    if (in >= 0 && ok >= 0 && cols[0] >= 0 && cols[1] >= 0 && cols[2] >= 0) {
      for (int k = 0; k < 3; ++k) {
        std::vector<double> v;
        for (const auto& row : t.rows) {
          if (row[in] != "1" || row[ok] != "1") continue;
          const double x = std::strtod(row[cols[k]].c_str(), nullptr);
          if (std::isfinite(x)) v.push_back(x);
        }
        r.cycle_stderr[2 + k] = lab::MeanWithError(v).stderr_;
      }
    }
  }
  return r;
}

ConvergenceAnalysis AnalyseConvergence(const ConvergencePlan& plan,
                                       const std::vector<std::string>& case_dirs,
                                       const std::vector<std::string>& status) {
  ConvergenceAnalysis a;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    CaseResult r;
    if (status[i] == "done") {
      r = ReadCaseResult(case_dirs[i]);
    } else {
      r.status = status[i];
      r.wall_time_s = r.steps = kNaN;
      r.value.fill(kNaN);
      r.cycle_stderr.fill(kNaN);
    }
    a.cases.push_back(r);
  }
  auto asked = [&](std::size_t j) {
    const auto& r = plan.ladders.results;
    return std::find(r.begin(), r.end(), kConvergenceResults[j]) != r.end();
  };

  // Statistical errors and which results enter the tolerance.
  const CaseResult& base = a.cases[0];
  for (std::size_t j = 0; j < kNumResults; ++j) {
    ResultSummary s;
    s.result = kConvergenceResults[j];
    s.base_value = base.value[j];
    std::vector<double> reps;
    for (const LadderEntry& e : plan.entries) {
      if (e.knob == Knob::kReplica) reps.push_back(a.cases[e.case_index].value[j]);
    }
    const Spread sp = SampleSpread(reps);
    s.rel_cycle_error = std::abs(base.cycle_stderr[j] / base.value[j]);
    s.rel_replica_error = std::abs(sp.std_dev / sp.mean);
    if (!asked(j)) {
      s.note = "not among the results asked for (--results)";
    } else if (!std::isfinite(base.value[j])) {
      s.note = "not measured on the scene itself";
    } else if (std::isfinite(base.cycle_stderr[j]) &&
               std::abs(base.value[j]) <= kNoiseSigmas * base.cycle_stderr[j]) {
      s.note = "not significantly different from 0 (|value| <= 2 cycle-to-cycle stderr)";
    } else if (s.result == "strain_rate" && base.regime == "shakedown") {
      s.note = "shakedown: the rate is 0 by classification";
    } else {
      s.counted = true;
    }
    a.results.push_back(s);
  }

  // With no result counted there is no error to speak of: every entry stays NaN.
  const bool any_counted = std::any_of(a.results.begin(), a.results.end(),
                                       [](const ResultSummary& r) { return r.counted; });

  // Rows: per ladder, the reference of every result.
  a.max_error.assign(plan.entries.size(), kNaN);
  std::vector<double> max_err(plan.entries.size(), 0.0);
  std::vector<bool> bad(plan.entries.size(), false);
  auto ladder_of = [&](std::size_t e) {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < plan.entries.size(); ++i) {
      if (plan.entries[i].knob == plan.entries[e].knob &&
          (plan.entries[i].knob != Knob::kDt ||
           plan.entries[i].integrator == plan.entries[e].integrator)) {
        v.push_back(i);
      }
    }
    return v;
  };
  for (std::size_t e = 0; e < plan.entries.size(); ++e) {
    const LadderEntry& entry = plan.entries[e];
    const CaseResult& c = a.cases[entry.case_index];
    const std::vector<std::size_t> ladder = ladder_of(e);
    for (std::size_t j = 0; j < kNumResults; ++j) {
      ConvergenceRow row;
      row.entry = e;
      row.result = j;
      row.value = c.value[j];
      row.cycle_stderr = c.cycle_stderr[j];
      if (entry.knob == Knob::kReplica) {
        std::vector<double> reps;
        for (std::size_t i : ladder) reps.push_back(a.cases[plan.entries[i].case_index].value[j]);
        const Spread sp = SampleSpread(reps);
        row.reference = {ReferenceKind::kNone, sp.mean, kNaN, "replica mean"};
      } else {
        std::vector<Rung> rungs;
        for (std::size_t i : ladder) {
          const CaseResult& ci = a.cases[plan.entries[i].case_index];
          rungs.push_back({plan.entries[i].h, ci.value[j], ci.cycle_stderr[j]});
        }
        row.reference = EstimateReference(rungs);
        double h_min = entry.h;
        for (std::size_t i : ladder) {
          if (a.cases[plan.entries[i].case_index].status == "done" &&
              std::isfinite(a.cases[plan.entries[i].case_index].value[j])) {
            h_min = std::min(h_min, plan.entries[i].h);
          }
        }
        row.is_reference = row.reference.kind == ReferenceKind::kFinest && entry.h == h_min &&
                           std::isfinite(row.value);
      }
      row.rel_error =
          row.is_reference ? kNaN : RelativeError(row.value, row.reference.value);
      if (a.results[j].counted && entry.knob != Knob::kReplica) {
        if (std::isfinite(row.rel_error)) {
          max_err[e] = std::max(max_err[e], row.rel_error);
        } else {
          bad[e] = true;
        }
      }
      a.rows.push_back(row);
    }
    if (c.status == "done" && !bad[e] && any_counted) a.max_error[e] = max_err[e];
  }
  return a;
}

Recommendation Recommend(const ConvergencePlan& plan, const ConvergenceAnalysis& a, double tol) {
  Recommendation r;
  r.tolerance = tol;
  auto pick = [&](Knob knob) {
    KnobPick p{false, 0, false, kNaN};
    double best_time = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < plan.entries.size(); ++e) {
      if (plan.entries[e].knob != knob || !std::isfinite(a.max_error[e])) continue;
      const double err = a.max_error[e];
      const double time = a.cases[plan.entries[e].case_index].wall_time_s;
      if (err <= tol && (!p.found || time < best_time)) {
        p = {true, e, true, err};
        best_time = time;
      } else if (!p.found && (!p.any || err < p.error)) {
        p = {false, e, true, err};  // the most accurate so far
      }
    }
    return p;
  };
  r.dt = pick(Knob::kDt);
  r.t0 = pick(Knob::kT0);
  r.n = pick(Knob::kN);
  r.estimated_error = r.dt.error + r.t0.error + r.n.error;
  return r;
}

}  // namespace app
