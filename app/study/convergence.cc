// The plan, the analysis and the recommendation of `ratchet study convergence`
// (study_convergence.h); the files and the runs are in study_convergence_io.cc.
#include "app/study/convergence.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "app/io/command_error.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/run/summary.h"
#include "app/formats/scene_file.h"
#include "app/study/stability.h"
#include "dem/biaxial/cycle_analysis.h"
#include "models/numbers.h"

namespace app {

namespace fs = std::filesystem;

namespace {

using models::kNaN;

std::string Setting(double v) { return models::FormatSignificant(v, 6); }

bool HasRepeats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

bool HasCyclicStage(const biaxial::BiaxialDef& d) {
  return std::any_of(d.stages.begin(), d.stages.end(), [](const biaxial::StageDef& s) {
    return s.kind == biaxial::StageKind::kCyclic;
  });
}

// summary.yaml figure at `path`: a {value, stderr} map gives both, a number gives its value.
void Figure(const YAML::Node& root,
            std::initializer_list<const char*> path,
            double* value,
            double* stderr_) {
  const YAML::Node n = SummaryNode(root, path);
  if (!n.IsDefined()) return;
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

std::size_t LastCyclicStage(const biaxial::BiaxialDef& d) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < d.stages.size(); ++i) {
    if (d.stages[i].kind == biaxial::StageKind::kCyclic) k = i;
  }
  return k;
}

double CyclePeriod(const biaxial::BiaxialDef& d) { return d.stages[LastCyclicStage(d)].period; }

double CycleDt(const biaxial::BiaxialDef& d) { return d.StageDt(LastCyclicStage(d)); }

dem::IntegratorType CycleIntegrator(const biaxial::BiaxialDef& d) {
  return d.StageIntegrator(LastCyclicStage(d));
}

std::string ToString(Knob k) {
  switch (k) {
    case Knob::kDt:
      return "dt";
    case Knob::kT0:
      return "t0";
    case Knob::kN:
      return "N";
    case Knob::kReplica:
      return "replica";
  }
  return "dt";
}

ConvergenceLadders ConvergenceLadders::Quick() {
  ConvergenceLadders l;
  l.dt_fractions = {0.8, 0.4, 0.2};
  l.t0_factors = {0.5, 1.0, 2.0};
  l.n_factors = {0.5, 1.0, 2.0};
  l.replicas = 4;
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
  if (l.seeds_per_rung < 1) p.push_back("seeds per rung must be >= 1");
  if (l.results.empty()) p.push_back("no result to measure");
  for (const std::string& r : l.results) {
    if (std::find(kConvergenceResults.begin(), kConvergenceResults.end(), r) ==
        kConvergenceResults.end()) {
      p.push_back("unknown result '" + r + "' (one of M_R, zeta, B_L, B_U, A_H_fit, strain_rate)");
    }
  }
  return p;
}

namespace {

// Adds the cases and ladder entries of a plan whose scene and ladders are set.
class PlanBuilder {
 public:
  explicit PlanBuilder(ConvergencePlan* plan) : plan_(*plan) {}

  // A case per distinct definition: a rung that equals the scene, or an earlier rung, shares
  // its run (a Verlet scene's dt is on the Verlet dt ladder, say). Returns its index.
  std::size_t AddCase(const std::string& id, biaxial::BiaxialDef def) {
    for (std::size_t i = 0; i < plan_.cases.size(); ++i) {
      biaxial::BiaxialDef same = def;
      same.name = plan_.cases[i].def.name;
      if (ResolvedSceneYaml(same) == ResolvedSceneYaml(plan_.cases[i].def)) return i;
    }
    if (id != "base") def.name = plan_.scene.name + "/" + id;
    ConvergenceCase c{id, def, ""};
    const std::vector<std::string> problems = def.Validate();
    for (const std::string& s : problems) c.refused += (c.refused.empty() ? "" : "; ") + s;
    plan_.cases.push_back(std::move(c));
    return plan_.cases.size() - 1;
  }

  // A rung: the definition at seeds_per_rung seeds.
  void AddRung(Knob knob, dem::IntegratorType in, double setting, double h, const std::string& id,
               const biaxial::BiaxialDef& def) {
    LadderEntry e{knob, in, setting, h, {}};
    for (int k = 0; k < plan_.ladders.seeds_per_rung; ++k) {
      biaxial::BiaxialDef d = def;
      d.seed = def.seed + static_cast<std::uint64_t>(k);
      e.cases.push_back(AddCase(k == 0 ? id : id + "-seed" + std::to_string(d.seed), d));
    }
    plan_.entries.push_back(e);
  }

  // The dt ladder of one integrator changes the time step, and for the other integrator the
  // integrator, of every stage after the compression (StageDef::dt, StageDef::integrator): the
  // rungs of both ladders cycle the scene's own compressed packing. (A dt or an integrator that
  // also changed the compression would give every rung another realisation of the packing, and
  // its differences would be the seed-to-seed spread, ±12 % in M_R at N = 400.)
  void AddDtLadder(dem::IntegratorType in) {
    const biaxial::BiaxialDef& scene = plan_.scene;
    biaxial::BiaxialDef d = scene;
    const bool own = in == scene.numerics.integrator;
    const double limit = d.DtLimit(in);  // [t_s]
    for (double f : plan_.ladders.dt_fractions) {
      const double dt = f * limit;
      for (biaxial::StageDef& st : d.stages) {
        if (st.kind == biaxial::StageKind::kCompression) continue;
        st.dt = own && dt == d.numerics.dt ? 0.0 : dt;
        st.integrator = own ? std::nullopt : std::optional<dem::IntegratorType>(in);
      }
      AddRung(Knob::kDt, in, f, dt, "dt-" + std::string(dem::ToString(in)) + "-" + Setting(f), d);
    }
  }

  // The t0 ladder: every cyclic stage's period times the factor; h = 1/t0.
  void AddT0Ladder() {
    const double t0 = CyclePeriod(plan_.scene);
    for (double f : plan_.ladders.t0_factors) {
      biaxial::BiaxialDef d = plan_.scene;
      for (biaxial::StageDef& s : d.stages) {
        if (s.kind == biaxial::StageKind::kCyclic) s.period *= f;
      }
      AddRung(Knob::kT0, plan_.scene.numerics.integrator, f, 1.0 / (f * t0), "t0-x" + Setting(f),
              d);
    }
  }

  // The N ladder: the particles times the factor; h = 1/N.
  void AddNLadder() {
    const biaxial::BiaxialDef& scene = plan_.scene;
    for (double f : plan_.ladders.n_factors) {
      biaxial::BiaxialDef d = scene;
      d.sample.particles = std::max(2, static_cast<int>(std::lround(f * scene.sample.particles)));
      AddRung(Knob::kN, scene.numerics.integrator, f, 1.0 / d.sample.particles,
              "N-x" + Setting(f), d);
    }
  }

 private:
  ConvergencePlan& plan_;
};

}  // namespace

ConvergencePlan PlanConvergence(const biaxial::BiaxialDef& scene, const ConvergenceLadders& ladders) {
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
  PlanBuilder b(&plan);
  // The scene and its other seeds first, so that the rungs that equal them share their ids.
  const int k_seeds = std::max(ladders.replicas, ladders.seeds_per_rung);
  std::vector<std::size_t> scene_seeds;
  for (int k = 0; k < k_seeds; ++k) {
    biaxial::BiaxialDef d = scene;
    d.seed = scene.seed + static_cast<std::uint64_t>(k);
    scene_seeds.push_back(b.AddCase(k == 0 ? "base" : "seed-" + std::to_string(d.seed), d));
  }
  for (dem::IntegratorType in : ladders.integrators) b.AddDtLadder(in);
  b.AddT0Ladder();
  b.AddNLadder();
  for (int k = 0; k < ladders.replicas; ++k) {
    const std::size_t c = scene_seeds[static_cast<std::size_t>(k)];
    plan.entries.push_back({Knob::kReplica, scene.numerics.integrator,
                            static_cast<double>(plan.cases[c].def.seed), 0.0, {c}});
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
          if (row[in] != "1" || row[ok] != "1" || row[cols[k]].empty()) continue;  // unmeasured
          const double x = std::strtod(row[cols[k]].c_str(), nullptr);
          if (std::isfinite(x)) v.push_back(x);
        }
        r.cycle_stderr[2 + k] = biaxial::MeanWithError(v).stderr_;
      }
    }
  }
  return r;
}

namespace {

// The results the study was asked to count (--results).
bool Asked(const ConvergencePlan& plan, std::size_t j) {
  const auto& r = plan.ladders.results;
  return std::find(r.begin(), r.end(), kConvergenceResults[j]) != r.end();
}

// Statistical errors of every result and whether it enters the tolerance; `replica_std` gets the
// seed-to-seed standard deviation of each.
std::vector<ResultSummary> SummariseResults(const ConvergencePlan& plan,
                                            const std::vector<CaseResult>& cases,
                                            std::array<double, kNumResults>* replica_std) {
  std::vector<ResultSummary> out;
  const CaseResult& base = cases[0];
  for (std::size_t j = 0; j < kNumResults; ++j) {
    ResultSummary s;
    s.result = kConvergenceResults[j];
    s.base_value = base.value[j];
    std::vector<double> reps;
    for (const LadderEntry& e : plan.entries) {
      if (e.knob == Knob::kReplica) reps.push_back(cases[e.case_index()].value[j]);
    }
    const Spread sp = SampleSpread(reps);
    (*replica_std)[j] = sp.std_dev;
    s.rel_cycle_error = std::abs(base.cycle_stderr[j] / base.value[j]);
    s.rel_replica_error = std::abs(sp.std_dev / sp.mean);
    if (!Asked(plan, j)) {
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
    out.push_back(s);
  }
  return out;
}

// Wall time per particle-step of each integrator [s]: the median over the finished runs.
std::map<dem::IntegratorType, double> StepCosts(const ConvergencePlan& plan,
                                                const std::vector<CaseResult>& cases) {
  std::map<dem::IntegratorType, double> rate;
  for (dem::IntegratorType in : {dem::IntegratorType::kGear5, dem::IntegratorType::kVelocityVerlet}) {
    std::vector<double> v;
    for (std::size_t i = 0; i < plan.cases.size(); ++i) {
      const CaseResult& c = cases[i];
      const biaxial::BiaxialDef& d = plan.cases[i].def;
      if (CycleIntegrator(d) == in && c.status == "done" && c.wall_time_s > 0 && c.steps > 0) {
        v.push_back(c.wall_time_s / (c.steps * d.sample.particles));
      }
    }
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    rate[in] = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  }
  return rate;
}

// One rung: the mean over its seeds, with its statistical error and its cost.
EntryResult RungResult(const ConvergencePlan& plan, const LadderEntry& e,
                       const std::vector<CaseResult>& cases,
                       const std::map<dem::IntegratorType, double>& rate,
                       const std::array<double, kNumResults>& replica_std) {
  EntryResult r;
  r.status = "done";
  r.wall_time_s = r.steps = 0.0;
  r.cost_s = kNaN;
  std::array<double, kNumResults> sum{}, se2{};
  std::array<int, kNumResults> n{};
  for (std::size_t ci : e.cases) {
    const CaseResult& c = cases[ci];
    if (c.status != "done") {
      if (r.status == "done") r.status = c.status;
      continue;
    }
    ++r.seeds;
    r.wall_time_s += c.wall_time_s;
    r.steps += c.steps;
    for (std::size_t j = 0; j < kNumResults; ++j) {
      if (!std::isfinite(c.value[j])) continue;
      sum[j] += c.value[j];
      se2[j] += c.cycle_stderr[j] * c.cycle_stderr[j];
      ++n[j];
    }
  }
  r.wall_time_s = r.seeds ? r.wall_time_s / r.seeds : kNaN;
  r.steps = r.seeds ? r.steps / r.seeds : kNaN;
  const biaxial::BiaxialDef& d0 = plan.cases[e.case_index()].def;
  const auto it = rate.find(CycleIntegrator(d0));
  r.cost_s = it == rate.end() ? kNaN : r.steps * d0.sample.particles * it->second;
  const double size = std::sqrt(static_cast<double>(plan.scene.sample.particles) /
                                plan.cases[e.case_index()].def.sample.particles);
  // The rungs of the t0 and dt ladders share their compressed packing bit for bit (they
  // change only the stages after the compression), so their differences carry the noise
  // within a run, not the seed-to-seed spread. A change of N changes the sample: another
  // realisation. (Without a compression first, the dt ladder changes every stage: another
  // trajectory.)
  const bool compresses_first = plan.scene.stages.front().kind == biaxial::StageKind::kCompression;
  const bool shared_packing = e.knob == Knob::kT0 || (e.knob == Knob::kDt && compresses_first);
  for (std::size_t j = 0; j < kNumResults; ++j) {
    // A result missing at one seed of a rung makes the rung's value NaN: a mean over fewer
    // seeds than the other rungs' would not compare like with like.
    const bool all = r.status == "done" && n[j] == static_cast<int>(e.cases.size());
    r.value[j] = all ? sum[j] / n[j] : kNaN;
    const double cycle = std::sqrt(se2[j]) / n[j];
    r.stat_error[j] = std::isfinite(replica_std[j]) && !shared_packing
                          ? replica_std[j] * size / std::sqrt(static_cast<double>(n[j]))
                          : cycle;
  }
  if (e.knob == Knob::kReplica) r.stat_error = cases[0].cycle_stderr;
  return r;
}

// The entries of the ladder entry `e` is on (the dt ladder is one per integrator).
std::vector<std::size_t> LadderOf(const ConvergencePlan& plan, std::size_t e) {
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < plan.entries.size(); ++i) {
    if (plan.entries[i].knob == plan.entries[e].knob &&
        (plan.entries[i].knob != Knob::kDt ||
         plan.entries[i].integrator == plan.entries[e].integrator)) {
      v.push_back(i);
    }
  }
  return v;
}

// Result j of entry e against its reference: the replica mean for replicas, else the estimate
// from the rungs of its ladder (Richardson or the finest rung, convergence_analysis.h).
ConvergenceRow RowOf(const ConvergencePlan& plan, const ConvergenceAnalysis& a, std::size_t e,
                     std::size_t j, const std::vector<std::size_t>& ladder) {
  const LadderEntry& entry = plan.entries[e];
  const EntryResult& c = a.entries[e];
  ConvergenceRow row;
  row.entry = e;
  row.result = j;
  row.value = c.value[j];
  row.cycle_stderr = a.cases[entry.case_index()].cycle_stderr[j];
  row.rel_error_bound = kNaN;
  if (entry.knob == Knob::kReplica) {
    std::vector<double> reps;
    for (std::size_t i : ladder) reps.push_back(a.entries[i].value[j]);
    const Spread sp = SampleSpread(reps);
    row.reference = {ReferenceKind::kNone, sp.mean, kNaN, kNaN, "replica mean"};
    row.rel_error = RelativeError(row.value, row.reference.value);
    return row;
  }
  std::vector<Rung> rungs;
  double h_min = entry.h;
  for (std::size_t i : ladder) {
    rungs.push_back({plan.entries[i].h, a.entries[i].value[j], a.entries[i].stat_error[j]});
    if (std::isfinite(a.entries[i].value[j])) h_min = std::min(h_min, plan.entries[i].h);
  }
  row.reference = EstimateReference(rungs);
  row.is_reference = row.reference.kind == ReferenceKind::kFinest && entry.h == h_min &&
                     std::isfinite(row.value);
  if (!row.is_reference) {
    row.rel_error = RelativeError(row.value, row.reference.value);
    row.rel_error_bound =
        row.rel_error + kNoiseSigmas * std::hypot(c.stat_error[j], row.reference.stat_error) /
                            std::abs(row.reference.value);
  } else {
    row.rel_error = kNaN;
  }
  return row;
}

// The rows of entry e, and its largest counted error and bound (left NaN for replicas, an
// unfinished rung, a counted result without an error, or when no result is counted).
void AddRows(const ConvergencePlan& plan, std::size_t e, bool any_counted, ConvergenceAnalysis* a) {
  const LadderEntry& entry = plan.entries[e];
  const std::vector<std::size_t> ladder = LadderOf(plan, e);
  double max_err = 0.0, max_bound = 0.0;
  bool bad = false;
  for (std::size_t j = 0; j < kNumResults; ++j) {
    const ConvergenceRow row = RowOf(plan, *a, e, j, ladder);
    if (entry.knob != Knob::kReplica && a->results[j].counted) {
      if (std::isfinite(row.rel_error) && std::isfinite(row.rel_error_bound)) {
        max_err = std::max(max_err, row.rel_error);
        max_bound = std::max(max_bound, row.rel_error_bound);
      } else {
        bad = true;
      }
    }
    a->rows.push_back(row);
  }
  if (entry.knob != Knob::kReplica && a->entries[e].status == "done" && !bad && any_counted) {
    a->max_error[e] = max_err;
    a->max_bound[e] = max_bound;
  }
}

}  // namespace

ConvergenceAnalysis AnalyseConvergence(const ConvergencePlan& plan,
                                       const std::vector<std::string>& case_dirs,
                                       const std::vector<std::string>& status) {
  ConvergenceAnalysis a;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    CaseResult r;  // every figure NaN
    r.status = status[i];
    a.cases.push_back(status[i] == "done" ? ReadCaseResult(case_dirs[i]) : r);
  }
  std::array<double, kNumResults> replica_std;
  a.results = SummariseResults(plan, a.cases, &replica_std);
  const std::map<dem::IntegratorType, double> rate = StepCosts(plan, a.cases);
  for (const LadderEntry& e : plan.entries) {
    a.entries.push_back(RungResult(plan, e, a.cases, rate, replica_std));
  }
  // With no result counted there is no error to speak of: every entry stays NaN.
  const bool any_counted = std::any_of(
      a.results.begin(), a.results.end(), [](const ResultSummary& r) { return r.counted; });
  a.max_error.assign(plan.entries.size(), kNaN);
  a.max_bound.assign(plan.entries.size(), kNaN);
  for (std::size_t e = 0; e < plan.entries.size(); ++e) AddRows(plan, e, any_counted, &a);
  return a;
}

Recommendation Recommend(const ConvergencePlan& plan, const ConvergenceAnalysis& a, double tol) {
  Recommendation r;
  r.tolerance = tol;
  auto pick = [&](Knob knob) {
    KnobPick p{false, 0, false, kNaN, kNaN};
    double best_time = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < plan.entries.size(); ++e) {
      if (plan.entries[e].knob != knob || !std::isfinite(a.max_bound[e])) continue;
      const double bound = a.max_bound[e];
      const double time = a.entries[e].cost_s;
      if (bound <= tol && (!p.found || time < best_time)) {
        p = {true, e, true, a.max_error[e], bound};
        best_time = time;
      } else if (!p.found && (!p.any || bound < p.bound)) {
        p = {false, e, true, a.max_error[e], bound};  // the tightest so far
      }
    }
    return p;
  };
  r.dt = pick(Knob::kDt);
  r.t0 = pick(Knob::kT0);
  r.n = pick(Knob::kN);
  r.estimated_error = r.dt.error + r.t0.error + r.n.error;
  r.error_bound = r.dt.bound + r.t0.bound + r.n.bound;
  return r;
}

}  // namespace app
