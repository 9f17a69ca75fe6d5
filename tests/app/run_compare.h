// Comparing two run directories of `ratchet simulate` (tests of --resume, of a stop by signal):
// cycles.csv, timeseries.csv, stages.csv and summary.yaml must be identical, all but
// run.wall_time_s, which measures the machine. Also the short scene those tests run, and its
// straight run.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <regex>
#include <string>

#include "app/io/atomic_file.h"
#include "app/formats/scene_file.h"
#include "app/run/simulate.h"

namespace testutil {

// 64 disks, a compression and 8 cycles with a checkpoint after each: a few seconds.
inline constexpr char kResumeScene[] = R"(
name: resume-test
sample: {particles: 64}
loading:
  stages:
    - type: compression
    - {type: cyclic, dsigma: 0.2, period: 400, cycles: 8}
output: {samples_per_cycle: 40, checkpoint_every_cycles: 1, plots: false}
)";

inline std::string Read(const std::string& path) { return rio::ReadWholeFile(path); }

inline std::string WithoutWallTime(const std::string& summary) {
  return std::regex_replace(summary, std::regex("wall_time_s: [^\\n]*"), "wall_time_s: X");
}

inline void ExpectSameResults(const std::string& a, const std::string& b) {
  EXPECT_EQ(Read(a + "/cycles.csv"), Read(b + "/cycles.csv"));
  EXPECT_EQ(Read(a + "/timeseries.csv"), Read(b + "/timeseries.csv"));
  EXPECT_EQ(Read(a + "/stages.csv"), Read(b + "/stages.csv"));
  EXPECT_EQ(WithoutWallTime(Read(a + "/summary.yaml")), WithoutWallTime(Read(b + "/summary.yaml")));
}

// A fresh per-process directory under the test temp dir (CTest runs the cases of one file in
// parallel processes): TEMP/<prefix><pid>_<name>.
inline std::string TempRunDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(::testing::TempDir()) /
                                  (prefix + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

// kResumeScene run straight through once per process, into TempRunDir(prefix, "straight").
inline const std::string& StraightResumeRun(const std::string& prefix) {
  static const std::string dir = [&] {
    const std::string d = TempRunDir(prefix, "straight");
    app::SimulateOptions o;
    o.out_dir = d;
    o.quiet = true;
    EXPECT_TRUE(app::Simulate(app::ParseScene(kResumeScene, "scene"), o).completed);
    return d;
  }();
  return dir;
}

}  // namespace testutil
