// `ratchet study paper` end to end on a reduced definition (two figures, three points, short runs
// of 100 disks): the outputs and their columns, a preparation searched once per sweep, --resume
// running nothing again, and refusals (a definition error naming file:line, a directory that
// holds a study without --resume).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/plot.h"
#include "tests/app/process_util.h"

namespace {

namespace fs = std::filesystem;
using testutil::RunRatchet;

constexpr const char* kBase = R"(name: tiny
seed: 1
sample: {particles: 100}
material: {normal_law: area, kn: 1.6e6, kt_over_kn: 0.33, friction: 0.1, normal_damping_time: 4000, tangential_damping_time: 800, wall_damping_time: 4000}
numerics: {integrator: gear5, dt: 0.05}
loading:
  P0_over_kn: 1.0e-3
  stages:
    - {type: compression, preparation: {solid_fraction: 0.82, tolerance: 0.01}}
    - {type: cyclic, dsigma: 0.2, period: 400, cycles: 8}
output: {samples_per_cycle: 50, checkpoint_every_cycles: 4, plots: false}
)";

constexpr const char* kSweep = R"(name: ds
base: base.yaml
axes:
  - key: loading.stages[1].dsigma
    values: [0.1, 0.2, 0.3]
)";

constexpr const char* kLaws = R"(max_stderr: 0.1
laws:
  - {name: "A_H ~ dsigma^a", figure: "7", sweep: ds.yaml, result: A_H, factor: dsigma, paper: 3, band: 0.3}
  - {name: "rate ~ dsigma^a", figure: 9b, sweep: ds.yaml, result: strain_rate, factor: dsigma, paper: 3, band: 0.3}
  - {name: "zeta", figure: "13", sweep: ds.yaml, kind: mean, result: zeta, factor: dsigma, paper: 0.35, band: 0.05}
  - {name: "B_U > B_L", figure: "8", sweep: all, kind: bu_gt_bl, paper: 1, band: 0}
)";

class StudyPaper : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("ratchet_study_paper_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "def");
    rio::WriteFileAtomically((root_ / "def/base.yaml").string(), kBase);
    rio::WriteFileAtomically((root_ / "def/ds.yaml").string(), kSweep);
    rio::WriteFileAtomically((root_ / "def/laws.yaml").string(), kLaws);
  }
  void TearDown() override { fs::remove_all(root_); }
  int Study(const std::vector<std::string>& extra, std::string* err) {
    std::vector<std::string> args = {"study", "paper", "--out", (root_ / "out").string(),
                                     "--definition", (root_ / "def").string(), "--jobs", "2",
                                     "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunRatchet(args, (root_ / "err.txt").string(), err);
  }
  fs::path root_;
};

TEST_F(StudyPaper, RunsFitsAndResumes) {
  std::string err;
  ASSERT_EQ(Study({}, &err), 0) << err;
  const fs::path out = root_ / "out";
  const rio::CsvTable t = rio::ReadCsv((out / "reproduction.csv").string());
  EXPECT_EQ(t.header, (std::vector<std::string>{"law", "paper_value", "paper_band", "value",
                                                "stderr", "runs", "cycles", "verdict"}));
  ASSERT_EQ(t.rows.size(), 4u);
  for (const auto& r : t.rows) {
    EXPECT_TRUE(r[7] == "within" || r[7] == "outside" || r[7] == "unresolved") << r[7];
  }
  // A_H is measured in every run: three runs of 8 cycles, an exponent with an error.
  EXPECT_EQ(t.rows[0][5], "3");
  EXPECT_EQ(t.rows[0][6], "8");
  EXPECT_FALSE(t.rows[0][3].empty());
  EXPECT_FALSE(t.rows[0][4].empty());
  EXPECT_TRUE(fs::exists(out / "report.md"));
  // The sweep it ran is done, with nothing left to run (not the estimate made before the runs).
  const std::string report = rio::ReadWholeFile((out / "report.md").string());
  EXPECT_NE(report.find("| ds | 3 | done | "), std::string::npos) << report;
  EXPECT_NE(report.find(" | 0 |\n"), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(out / "study.yaml"));
  // One preparation for the sweep; every member compressed at the friction it found.
  ASSERT_TRUE(fs::exists(out / "ds/preparation/summary.yaml"));
  const std::string member = rio::ReadWholeFile((out / "ds/runs/members/m0000/scene.resolved.yaml").string());
  EXPECT_NE(member.find("preparation:\n        friction:"), std::string::npos) << member;
  EXPECT_EQ(member.find("solid_fraction: 0.82"), std::string::npos);
  // Not again without --resume; with it, nothing runs again and the table is the same.
  EXPECT_NE(Study({}, &err), 0);
  EXPECT_NE(err.find("--resume"), std::string::npos) << err;
  const std::string before = rio::ReadWholeFile((out / "reproduction.csv").string());
  const auto stamp = fs::last_write_time(out / "ds/runs/members/m0000/summary.yaml");
  ASSERT_EQ(Study({"--resume"}, &err), 0) << err;
  EXPECT_EQ(rio::ReadWholeFile((out / "reproduction.csv").string()), before);
  EXPECT_EQ(fs::last_write_time(out / "ds/runs/members/m0000/summary.yaml"), stamp);
}

TEST_F(StudyPaper, ABudgetTooSmallRunsNothingAndSaysWhatItNeeds) {
  std::string err;
  ASSERT_EQ(Study({"--budget", "0.0001", "--figures", "7"}, &err), 0) << err;
  const std::string report = rio::ReadWholeFile((root_ / "out/report.md").string());
  EXPECT_NE(report.find("not run: needs about"), std::string::npos) << report;
  EXPECT_FALSE(fs::exists(root_ / "out/ds/runs"));
  const rio::CsvTable t = rio::ReadCsv((root_ / "out/reproduction.csv").string());
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][7], "unresolved");
}

// The figure's key and axis name a result in words: the raw key strain_rate would make gnuplot
// set its "r" as a subscript (the gnuplot script beside the PNG is what is drawn). Every regime
// counts here, so that the 8-cycle runs give the rate law points to draw.
TEST_F(StudyPaper, TheRateFigureNamesTheStrainRateInWords) {
  if (!rio::GnuplotAvailable()) GTEST_SKIP() << "no gnuplot: the study draws no figure";
  rio::WriteFileAtomically(
      (root_ / "def/laws.yaml").string(),
      "max_stderr: 0.1\nlaws:\n  - {name: \"rate ~ dsigma^a\", figure: 9b, sweep: ds.yaml, "
      "result: strain_rate, factor: dsigma, paper: 3, band: 0.3, pool_trend: false, "
      "regimes: [ratcheting, decaying, undetermined, shakedown]}\n");
  std::string err;
  ASSERT_EQ(Study({}, &err), 0) << err;
  const fs::path gp = root_ / "out/fig9b.png.gp";
  ASSERT_TRUE(fs::exists(gp)) << "no figure: the rate law had no points to draw";
  const std::string script = rio::ReadWholeFile(gp.string());
  EXPECT_NE(script.find("strain rate (runs)"), std::string::npos) << script;
  EXPECT_NE(script.find("strain rate fit"), std::string::npos) << script;
  EXPECT_NE(script.find("strain rate [1/cycle]"), std::string::npos) << script;
  EXPECT_NE(script.find("Δσ [P0]"), std::string::npos) << script;
  EXPECT_EQ(script.find("strain_rate"), std::string::npos) << script;
  // The ladder's ends are not drawn on the border.
  EXPECT_NE(script.find("set offsets graph"), std::string::npos) << script;
}

}  // namespace
