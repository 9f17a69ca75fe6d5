// `ratchet demo` end to end on a tiny sweep (the built-in one takes minutes: it is exercised by
// `make demo`): runs, fits, calibration over the sweep, every export, the plot and the report.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "app/io/atomic_file.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr char kTinySweep[] = R"(
name: tiny-demo
base: default
overrides:
  sample.particles: 36
  material.kn: 1.0e8
  loading.stages[1].period: 300
  loading.stages[1].cycles: 6
  output.plots: false
axes:
  - key: loading.P0_over_kn
    values: [2.0e-4, 1.0e-3]
  - key: loading.stages[1].dsigma
    values: [0.1, 0.3]
)";

TEST(Demo, RunsTheWholeJobOnASweep) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("ratchet_demo_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string sweep = (dir / "tiny.yaml").string();
  rio::WriteFileAtomically(sweep, kTinySweep);
  const std::string out = (dir / "out").string(), log = (dir / "log.txt").string();
  const std::string cmd = std::string(RATCHET_BINARY_DIR) + "/ratchet demo --out '" + out +
                          "' --sweep '" + sweep + "' --jobs 2 --quiet > '" + log + "' 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string report = rio::ReadWholeFile(log);
  ASSERT_EQ(WEXITSTATUS(status), 0) << report;
  EXPECT_THAT(report, HasSubstr("ratchet demo: virtual-lab runs"));
  EXPECT_THAT(report, HasSubstr("calibrated models"));
  EXPECT_THAT(report, HasSubstr("k-theta"));
  // Which law each design card carries is said, not only written (issue 13).
  EXPECT_THAT(report, HasSubstr("design exports (the model each card carries, chosen by AICc"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "sweep" / "index.csv"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "material.yaml"));
  // calibrate draws the data with each fitted law beside the material file (Figs. 9, 12).
  for (const char* f : {"material_k-theta.png", "material_uzan.png", "material_mepdg.png",
                        "mr_theta.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  for (const char* f : {"card.yaml", "card.json", "kenlayer.txt", "gt-pave.txt", "material.csv",
                        "design-modulus.txt"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / "export" / f)) << f;
  }
  // Every finished run carries its hysteresis fit in summary.yaml (simulate fits its loops).
  const std::string summary = rio::ReadWholeFile((fs::path(out) / "sweep/members/m0000/summary.yaml").string());
  EXPECT_THAT(summary, HasSubstr("hysteresis:"));
  // The members of one P0 share their compression (issue 14): 2 packings for the 4 runs.
  int packings = 0;
  for (const auto& e : fs::directory_iterator(fs::path(out) / "sweep" / "compressions")) {
    packings += e.path().extension() == ".bin";
  }
  EXPECT_EQ(packings, 2);
  EXPECT_TRUE(fs::exists(fs::path(out) / "sweep/members/m0001/compression_cache.yaml"));
  // Running it again continues from what is there.
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << rio::ReadWholeFile(log);
}

}  // namespace
