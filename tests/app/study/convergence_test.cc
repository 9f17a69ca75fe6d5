// `ratchet study convergence` and `ratchet simulate --tolerance` end to end on a small scene
// (issue 7; docs/numerics.md).
#include "app/study/convergence.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/plot.h"
#include "app/formats/scene_file.h"
#include "app/run/compression_cache.h"
#include "app/study/stability.h"
#include "tests/app/process_util.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using testutil::RunRatchet;

// About 2 s a run on one core: N = 100, six cycles of t0 = 1000 t_s.
constexpr char kScene[] = R"(
name: small
sample: {particles: 100}
loading:
  stages:
    - type: compression
    - {type: cyclic, dsigma: 0.14, period: 1000, cycles: 6}
output: {samples_per_cycle: 100}
)";

// Seven runs: the scene, dt at 0.8, 0.4 and 0.2 of the Gear-5 limit, t0 x 2, N x 0.5, seed 2.
// The tolerance counts M_R and zeta (so small a sample has noisy loops and strain rates).
const std::vector<std::string> kLadders = {"--integrators",
                                           "gear5",
                                           "--dt-fractions",
                                           "0.8,0.4,0.2",
                                           "--t0-factors",
                                           "1,2",
                                           "--n-factors",
                                           "0.5,1",
                                           "--replicas",
                                           "2",
                                           "--results",
                                           "M_R,zeta"};

std::string Dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) /
                     ("ratchet_convergence_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d.string();
}

std::string SceneFile(const std::string& name, const std::string& text) {
  const std::string p = Dir(name) + ".yaml";
  rio::WriteFileAtomically(p, text);
  return p;
}

std::vector<std::string> Args(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

// The study, run once for the whole file (CTest runs each TEST in a process of its own, so the
// checks that need it are steps of one TEST).
struct Study {
  std::string scene, dir;
  int status = -1;
  std::string err;
};
const Study& TheStudy() {
  static const Study study = [] {
    Study s;
    s.scene = SceneFile("scene", kScene);
    s.dir = Dir("study");
    s.status = RunRatchet(
        Args({"study", "convergence", s.scene, "--out", s.dir, "--jobs", "2", "--quiet"}, kLadders),
        s.dir + ".stderr",
        &s.err);
    return s;
  }();
  return study;
}

double Cell(const rio::CsvTable& t, std::size_t row, const std::string& col) {
  return std::strtod(t.rows[row][t.ColumnIndex(col)].c_str(), nullptr);
}
const std::string& Text(const rio::CsvTable& t, std::size_t row, const std::string& col) {
  return t.rows[row][t.ColumnIndex(col)];
}

void WritesTheErrorOfEveryResultBesideItsStatisticalError(const Study& s) {
  const rio::CsvTable t = rio::ReadCsv(s.dir + "/convergence.csv");
  ASSERT_EQ(
      t.header,
      std::vector<std::string>(std::begin(kConvergenceColumns), std::end(kConvergenceColumns)));
  // (3 dt + 2 t0 + 2 N + 2 replica rungs) x 6 results.
  ASSERT_EQ(t.rows.size(), 9u * kNumResults);
  int references = 0, dt_rows = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    EXPECT_EQ(Text(t, r, "status"), "done") << Text(t, r, "case");
    EXPECT_GT(Cell(t, r, "wall_time_s"), 0.0);
    EXPECT_GT(Cell(t, r, "steps"), 0.0);
    if (Text(t, r, "result") == "strain_rate") {
      EXPECT_EQ(Text(t, r, "counted"), "0");
    }
    if (Text(t, r, "result") != "M_R") continue;
    // M_R is measured on every rung, with both statistical errors beside the discretisation one.
    EXPECT_TRUE(std::isfinite(Cell(t, r, "value")));
    EXPECT_GT(Cell(t, r, "rel_cycle_error"), 0.0);
    EXPECT_GT(Cell(t, r, "rel_replica_error"), 0.0);
    EXPECT_EQ(Text(t, r, "counted"), "1");
    const bool is_ref = Text(t, r, "reference_note") == "this rung is the reference";
    references += is_ref;
    if (Text(t, r, "knob") == "dt") {
      ++dt_rows;
      EXPECT_EQ(Text(t, r, "integrator"), "gear5");
    }
    if (Text(t, r, "knob") != "replica" && !is_ref) {
      const double rel = Cell(t, r, "rel_error");
      EXPECT_NEAR(rel, std::abs(Cell(t, r, "value") / Cell(t, r, "reference") - 1.0), 1e-12);
      EXPECT_TRUE(Text(t, r, "dominant") == "discretisation" ||
                  Text(t, r, "dominant") == "statistical");
    }
  }
  EXPECT_EQ(dt_rows, 3);
  EXPECT_LE(references, 3);  // at most the finest rung of each of the three ladders
  for (const char* f : {"study.yaml", "scene.resolved.yaml", "recommended.yaml", "index.csv"}) {
    EXPECT_TRUE(fs::exists(s.dir + "/" + f)) << f;
  }
  if (rio::GnuplotAvailable()) {
    EXPECT_GT(fs::file_size(s.dir + "/convergence.png"), 1000u);
    EXPECT_TRUE(fs::exists(s.dir + "/convergence_M_R.png"));
  }
  // The t0 and dt rungs share the compressed packing bit for bit (so their differences carry
  // only the noise within a run); an N rung is another sample.
  auto compression = [&](const std::string& id) {
    const rio::CsvTable ts = rio::ReadCsv(s.dir + "/members/" + id + "/timeseries.csv");
    std::vector<std::vector<std::string>> rows;
    for (const auto& row : ts.rows) {
      if (row[ts.ColumnIndex("stage")] == "0") rows.push_back(row);
    }
    return rows;
  };
  const auto base = compression("base");
  ASSERT_GT(base.size(), 10u);
  EXPECT_EQ(compression("t0-x2"), base);
  EXPECT_EQ(compression("dt-gear5-0.8"), base);
  EXPECT_EQ(compression("dt-gear5-0.2"), base);
  // The dt rungs are the fractions of the stability limit, in the cyclic stage.
  const biaxial::BiaxialDef scene = ReadScene(s.scene);
  // index.csv has the study's knobs as its axes: the compression's numerics, and the cyclic
  // stage's period, dt and integrator, each as the member ran it (StudySweep).
  const rio::CsvTable index = rio::ReadCsv(s.dir + "/index.csv");
  ASSERT_EQ(index.rows.size(), 7u);
  for (std::size_t r = 0; r < index.rows.size(); ++r) {
    const std::string& id = Text(index, r, "id");
    const biaxial::BiaxialDef ran = ReadScene(s.dir + "/members/" + id + "/scene.resolved.yaml");
    EXPECT_EQ(Text(index, r, "numerics.integrator"), "gear5") << id;
    EXPECT_EQ(Text(index, r, "loading.stages[1].integrator"), "gear5") << id;
    EXPECT_EQ(Cell(index, r, "numerics.dt"), ran.numerics.dt) << id;
    EXPECT_EQ(Cell(index, r, "loading.stages[1].dt"), ran.StageDt(1)) << id;
    EXPECT_EQ(Cell(index, r, "loading.stages[1].period"), ran.stages[1].period) << id;
    EXPECT_EQ(Cell(index, r, "sample.particles"), ran.sample.particles) << id;
  }
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (Text(t, r, "knob") == "dt") {
      EXPECT_DOUBLE_EQ(Cell(t, r, "dt"), Cell(t, r, "setting") * scene.DtLimit());
      const biaxial::BiaxialDef ran =
          ReadScene(s.dir + "/members/" + Text(t, r, "case") + "/scene.resolved.yaml");
      EXPECT_EQ(ran.StageDt(1), Cell(t, r, "dt"));
      EXPECT_EQ(ran.StageDt(0), scene.numerics.dt);
    }
  }
}

void ReadsBackAndResumesWithoutRunningAgain(const Study& s) {
  const std::string csv = rio::ReadWholeFile(s.dir + "/convergence.csv");
  std::string err;
  // Without --resume the directory is refused.
  EXPECT_NE(RunRatchet(Args({"study", "convergence", s.scene, "--out", s.dir, "--quiet"}, kLadders),
                       s.dir + ".stderr2",
                       &err),
            0);
  EXPECT_NE(err.find("holds a convergence study already"), std::string::npos) << err;
  // With --resume every run is complete: the same table (wall times come from the summaries).
  ASSERT_EQ(
      RunRatchet(
          Args({"study", "convergence", s.scene, "--out", s.dir, "--resume", "--quiet"}, kLadders),
          s.dir + ".stderr3",
          &err),
      0)
      << err;
  EXPECT_EQ(rio::ReadWholeFile(s.dir + "/convergence.csv"), csv);
  // Other ladders in the same directory are refused.
  std::vector<std::string> other = kLadders;
  other[3] = "0.8,0.4";
  EXPECT_NE(
      RunRatchet(
          Args({"study", "convergence", s.scene, "--out", s.dir, "--resume", "--quiet"}, other),
          s.dir + ".stderr4",
          &err),
      0);
  EXPECT_NE(err.find("differs from the one that ran there"), std::string::npos) << err;
  // The library reads the same plan and analysis back.
  const StudyOnDisk back = ReadConvergenceStudy(s.dir);
  EXPECT_EQ(back.plan.cases.size(), 7u);
  EXPECT_EQ(ConvergenceCsv(back.plan, back.analysis), csv);
}

void SimulateWithAToleranceTakesTheStudysSetting(const Study& s) {
  const StudyOnDisk study = ReadConvergenceStudy(s.dir);
  const biaxial::BiaxialDef scene = ReadScene(s.scene);
  // So small a sample (N = 100) scatters by tens of percent from seed to seed, and the error
  // bounds with it: take the tolerance that admits the cheapest rung of the dt and t0 ladders.
  const Recommendation any = Recommend(study.plan, study.analysis, 1e9);
  ASSERT_TRUE(any.dt.found && any.t0.found);
  const double tol = std::max(any.dt.bound, any.t0.bound);
  const Recommendation rec = Recommend(study.plan, study.analysis, tol);
  ASSERT_TRUE(rec.dt.found && rec.t0.found);
  EXPECT_EQ(rec.dt.entry, any.dt.entry);
  EXPECT_EQ(rec.t0.entry, any.t0.entry);
  // Just below it the cheaper of the two picks is no longer admitted.
  const Recommendation tighter = Recommend(study.plan, study.analysis, 0.999 * tol);
  EXPECT_FALSE(tighter.dt.found && tighter.t0.found && tighter.dt.entry == rec.dt.entry &&
               tighter.t0.entry == rec.t0.entry);
  std::string chosen;
  const biaxial::BiaxialDef d = ApplyTolerance(scene, study, s.dir, tol, &chosen);
  EXPECT_EQ(d.numerics.dt,
            study.plan.cases[study.plan.entries[rec.dt.entry].case_index()].def.numerics.dt);
  EXPECT_EQ(d.stages[1].period, scene.stages[1].period * study.plan.entries[rec.t0.entry].setting);
  EXPECT_NE(chosen.find("tolerance"), std::string::npos);

  const std::string run = Dir("tolerant_run");
  std::string err;
  ASSERT_EQ(RunRatchet({"simulate",
                        s.scene,
                        "--out",
                        run,
                        "--quiet",
                        "--tolerance",
                        rio::FormatDouble(tol),
                        "--study",
                        s.dir},
                       run + ".stderr",
                       &err),
            0)
      << err;
  const biaxial::BiaxialDef ran = ReadScene(run + "/scene.resolved.yaml");
  EXPECT_EQ(ran.numerics.dt, d.numerics.dt);
  EXPECT_EQ(ran.numerics.integrator, d.numerics.integrator);
  EXPECT_EQ(ran.stages[1].period, d.stages[1].period);
  EXPECT_TRUE(fs::exists(run + "/summary.yaml"));
  fs::remove_all(run);
}

void SimulateRefusesAToleranceTheStudyCannotMeetOrAnotherScene(const Study& s) {
  const std::string run = Dir("refused_run");
  std::string err;
  EXPECT_NE(
      RunRatchet(
          {"simulate", s.scene, "--out", run, "--quiet", "--tolerance", "1e-9", "--study", s.dir},
          run + ".stderr",
          &err),
      0);
  EXPECT_NE(err.find("within the tolerance"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(run + "/summary.yaml"));
  EXPECT_FALSE(fs::exists(run + "/tolerance.yaml"));

  std::string other = kScene;
  other.replace(other.find("sample:"), 7, "material: {friction: 0.3}\nsample:");
  const std::string other_scene = SceneFile("other_scene", other);
  EXPECT_NE(
      RunRatchet(
          {"simulate", other_scene, "--out", run, "--quiet", "--tolerance", "10", "--study", s.dir},
          run + ".stderr",
          &err),
      0);
  EXPECT_NE(err.find("differs from the scene of the study"), std::string::npos) << err;
  EXPECT_NE(err.find("friction"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(run + "/summary.yaml"));
  // A study directory that is not one.
  EXPECT_NE(
      RunRatchet(
          {"simulate", s.scene, "--out", run, "--quiet", "--tolerance", "0.1", "--study", run},
          run + ".stderr",
          &err),
      0);
  EXPECT_NE(err.find("study.yaml"), std::string::npos) << err;
}

TEST(StudyConvergence, WritesReadsBackResumesAndGuidesSimulate) {
  const Study& s = TheStudy();
  ASSERT_EQ(s.status, 0) << s.err;
  {
    SCOPED_TRACE("the error of every result beside its statistical error");
    WritesTheErrorOfEveryResultBesideItsStatisticalError(s);
  }
  {
    SCOPED_TRACE("read back, and resumed without running again");
    ReadsBackAndResumesWithoutRunningAgain(s);
  }
  {
    SCOPED_TRACE("simulate --tolerance takes the study's setting");
    SimulateWithAToleranceTakesTheStudysSetting(s);
  }
  {
    SCOPED_TRACE("simulate --tolerance refuses what the study cannot meet, and another scene");
    SimulateRefusesAToleranceTheStudyCannotMeetOrAnotherScene(s);
  }
}

// Without --study, simulate --tolerance runs the default study into DIR/convergence first (on a
// tiny scene here: 22 runs of N <= 60, six cycles of t0 <= 1200 t_s), and a second call reuses it.
TEST(StudyConvergence, SimulateWithoutAStudyRunsOneFirstAndReusesIt) {
  const std::string scene = SceneFile("tiny", R"(
name: tiny
sample: {particles: 30}
loading:
  stages:
    - type: compression
    - {type: cyclic, dsigma: 0.14, period: 300, cycles: 6}
output: {samples_per_cycle: 40, plots: false}
)");
  const std::string run = Dir("auto_study_run");
  std::string err;
  // So small a sample cannot meet 5 %: refused after the study, and no run is written.
  EXPECT_NE(
      RunRatchet({"simulate", scene, "--out", run, "--quiet", "--tolerance", "0.05", "--jobs", "2"},
                 run + ".stderr",
                 &err),
      0);
  EXPECT_NE(err.find("within the tolerance 5%"), std::string::npos) << err;
  EXPECT_NE(err.find("seed-to-seed spread"), std::string::npos) << err;
  ASSERT_TRUE(fs::exists(run + "/convergence/convergence.csv"));
  EXPECT_FALSE(fs::exists(run + "/summary.yaml"));
  const StudyOnDisk study = ReadConvergenceStudy(run + "/convergence");
  EXPECT_EQ(study.plan.cases.size(), 22u);  // the default ladders
  const auto base_time = fs::last_write_time(run + "/convergence/members/base/summary.yaml");

  // Any tolerance the study can meet: the study is reused (no run again) and the run written.
  const Recommendation any = Recommend(study.plan, study.analysis, 1e300);
  ASSERT_TRUE(any.dt.found && any.t0.found);
  const double tol = std::max(any.dt.bound, any.t0.bound);
  ASSERT_EQ(RunRatchet(
                {"simulate", scene, "--out", run, "--quiet", "--tolerance", rio::FormatDouble(tol)},
                run + ".stderr",
                &err),
            0)
      << err;
  EXPECT_EQ(fs::last_write_time(run + "/convergence/members/base/summary.yaml"), base_time);
  const biaxial::BiaxialDef ran = ReadScene(run + "/scene.resolved.yaml");
  EXPECT_EQ(ran.numerics.dt,
            study.plan.cases[study.plan.entries[any.dt.entry].case_index()].def.numerics.dt);
  EXPECT_EQ(ran.stages[1].period, 300.0 * study.plan.entries[any.t0.entry].setting);
  EXPECT_NE(rio::ReadWholeFile(run + "/tolerance.yaml").find("chosen: "), std::string::npos);
  EXPECT_TRUE(fs::exists(run + "/summary.yaml"));
}

// The integrator study of issue 14 (data/scenes/integrator/run_study.sh, docs/numerics.md): its
// ladders over its four scenes give only valid cases, 13 per scene, of which 3 compress (the
// Gear-5 rungs share one packing, the Verlet rungs another, the replica its own).
TEST(StudyConvergence, TheIntegratorStudyIsFourValidStudiesOfThreeCompressionsEach) {
  const std::string dir = std::string(RATCHET_SOURCE_DIR) + "/data/scenes/integrator/";
  const std::string script = rio::ReadWholeFile(dir + "run_study.sh");
  EXPECT_NE(script.find("\nladders=\"--tolerance 0.01 --integrators gear5,verlet --dt-fractions "
                        "0.8,0.4,0.2,0.1 --t0-factors 1,2,4,8 --n-factors 1 --replicas 2\"\n"),
            std::string::npos)
      << "the ladders below are those of run_study.sh";
  ConvergenceLadders ladders;
  ladders.dt_fractions = {0.8, 0.4, 0.2, 0.1};
  ladders.t0_factors = {1, 2, 4, 8};
  ladders.n_factors = {1};
  ladders.replicas = 2;
  for (const char* scene : {"default", "high_p0", "high_kt", "large_dsigma"}) {
    const std::string path = dir + scene + ".yaml";
    EXPECT_NE(script.find(std::string(" ") + scene), std::string::npos) << scene;
    const ConvergencePlan plan = PlanConvergence(ReadScene(path), ladders);
    EXPECT_EQ(plan.cases.size(), 13u) << scene;
    std::set<std::string> keys;
    for (const ConvergenceCase& c : plan.cases) {
      EXPECT_EQ(c.refused, "") << path << ": " << c.id;
      keys.insert(SharedCompressionKey(c.def).value().hex);
    }
    EXPECT_EQ(keys.size(), 3u) << scene;
  }
}

TEST(StudyConvergence, BadArgumentsAreRefusedBeforeAnyRun) {
  const std::string scene = SceneFile("bad_args", kScene);
  const std::string dir = Dir("bad_args_out");
  std::string err;
  EXPECT_NE(RunRatchet({"study", "convergence", scene, "--out", dir, "--dt-fractions", "0.5,1.5"},
                       dir + ".stderr",
                       &err),
            0);
  EXPECT_NE(err.find("1.5"), std::string::npos) << err;
  EXPECT_NE(
      RunRatchet(
          {"study", "convergence", scene, "--out", dir, "--tolerance", "0"}, dir + ".stderr", &err),
      0);
  EXPECT_NE(err.find("tolerance"), std::string::npos) << err;
  EXPECT_NE(RunRatchet({"study", "convergence", scene, "--out", dir, "--results", "M_R,mr"},
                       dir + ".stderr",
                       &err),
            0);
  EXPECT_NE(err.find("'mr'"), std::string::npos) << err;
  EXPECT_NE(
      RunRatchet(
          {"study", "convergence", scene, "--out", dir, "--replicas", "0"}, dir + ".stderr", &err),
      0);
  EXPECT_NE(err.find("--replicas: must be >= 2, got 0"), std::string::npos) << err;  // the flag check (issue 12)
  // A directory that holds some other sweep is not taken over.
  fs::create_directories(dir);
  rio::WriteFileAtomically(dir + "/index.csv", "id,status\n");
  EXPECT_NE(
      RunRatchet({"study", "convergence", scene, "--out", dir, "--resume"}, dir + ".stderr", &err),
      0);
  EXPECT_NE(err.find("holds a sweep that is not a convergence study"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir + "/study.yaml"));
  fs::remove(dir + "/index.csv");
  std::string no_cycles = kScene;
  no_cycles.erase(no_cycles.find("    - {type: cyclic"),
                  no_cycles.find("output:") - no_cycles.find("    - {type: cyclic"));
  const std::string nc = SceneFile("no_cycles", no_cycles);
  EXPECT_NE(RunRatchet({"study", "convergence", nc, "--out", dir}, dir + ".stderr", &err), 0);
  EXPECT_NE(err.find("no cyclic stage"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir + "/members"));
}

// Removes what the tests wrote (the study is shared by the whole file).
class CleanUp : public ::testing::Environment {
 public:
  void TearDown() override {
    const fs::path tmp(::testing::TempDir());
    const std::string prefix = "ratchet_convergence_" + std::to_string(getpid()) + "_";
    for (const auto& e : fs::directory_iterator(tmp)) {
      if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path());
    }
  }
};
const auto* const kCleanUp = ::testing::AddGlobalTestEnvironment(new CleanUp);

}  // namespace
}  // namespace app
