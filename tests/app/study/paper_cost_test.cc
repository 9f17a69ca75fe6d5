// tests/app/study/paper_cost_test.cc
// The paper study's budget (app/study/paper.h, CostPerParticleStep): the cost of a particle-step
// is measured on the study directory's finished runs (the median of wall time over steps x
// particles), from three runs on; below three, or with nothing readable, the fixed figure. A run
// still in progress (a checkpoint beside its summary) and a summary without the keys do not count.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/io/atomic_file.h"
#include "app/study/paper.h"

namespace app {
namespace {

namespace fs = std::filesystem;

class PaperCost : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / "paper_cost_test";
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A member of sweep `sweep` whose summary says it took `wall` s for steps x particles.
  fs::path Run(const std::string& sweep, const std::string& id, double wall, double steps,
               double particles) {
    const fs::path dir = root_ / sweep / "runs" / "members" / id;
    fs::create_directories(dir);
    rio::WriteFileAtomically((dir / "summary.yaml").string(),
                             "run:\n  steps: " + std::to_string(steps) + "\n  wall_time_s: " +
                                 std::to_string(wall) + "\n  particles: " +
                                 std::to_string(particles) + "\n");
    return dir;
  }
  fs::path root_;
};

TEST_F(PaperCost, BelowThreeFinishedRunsTheFixedFigure) {
  int runs = -1;
  const double fixed = CostPerParticleStep(root_.string(), &runs);
  EXPECT_EQ(runs, 0);
  EXPECT_DOUBLE_EQ(fixed, 2e-7);
  Run("fig7", "m0000", 100.0, 1e6, 100.0);
  Run("fig7", "m0001", 200.0, 1e6, 100.0);
  EXPECT_DOUBLE_EQ(CostPerParticleStep(root_.string(), &runs), fixed);
  EXPECT_EQ(runs, 0);
  EXPECT_DOUBLE_EQ(CostPerParticleStep((root_ / "none").string(), &runs), fixed);
}

TEST_F(PaperCost, TheMedianOverTheFinishedRunsOfEverySweep) {
  Run("fig7", "m0000", 100.0, 1e6, 100.0);   // 1e-6
  Run("fig7", "m0001", 300.0, 1e6, 100.0);   // 3e-6
  Run("fig9a", "m0000", 200.0, 2e6, 50.0);   // 2e-6
  int runs = 0;
  EXPECT_DOUBLE_EQ(CostPerParticleStep(root_.string(), &runs), 2e-6);
  EXPECT_EQ(runs, 3);
  Run("fig9a", "m0001", 400.0, 1e6, 100.0);  // 4e-6: an even count takes the middle two's mean
  EXPECT_DOUBLE_EQ(CostPerParticleStep(root_.string(), &runs), 2.5e-6);
  EXPECT_EQ(runs, 4);
}

TEST_F(PaperCost, RunsInProgressAndUnreadableSummariesDoNotCount) {
  Run("fig7", "m0000", 100.0, 1e6, 100.0);
  Run("fig7", "m0001", 300.0, 1e6, 100.0);
  const fs::path running = Run("fig7", "m0002", 1e6, 1e6, 100.0);
  rio::WriteFileAtomically((running / "checkpoint.bin").string(), "x");
  const fs::path odd = root_ / "fig7" / "runs" / "members" / "m0003";
  fs::create_directories(odd);
  rio::WriteFileAtomically((odd / "summary.yaml").string(), "run: {cycles: 3}\n");
  const fs::path broken = root_ / "fig7" / "runs" / "members" / "m0004";
  fs::create_directories(broken);
  rio::WriteFileAtomically((broken / "summary.yaml").string(), "run: [unclosed\n");
  Run("fig7", "m0005", 0.0, 1e6, 100.0);  // no time measured
  int runs = -1;
  EXPECT_DOUBLE_EQ(CostPerParticleStep(root_.string(), &runs), 2e-7);  // two count: too few
  EXPECT_EQ(runs, 0);
  Run("fig7", "m0006", 200.0, 1e6, 100.0);
  EXPECT_DOUBLE_EQ(CostPerParticleStep(root_.string(), &runs), 2e-6);
  EXPECT_EQ(runs, 3);
}

}  // namespace
}  // namespace app
