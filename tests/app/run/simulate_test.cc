// `ratchet simulate` end to end: the run directory, refusing to overwrite, --resume after a
// stop and after kill -9 giving the same cycles.csv, timeseries.csv and summary.yaml (all but
// run.wall_time_s, which measures the machine), and bad scenes failing with file:line: key.
#include "app/run/simulate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "app/io/command_error.h"
#include "app/io/atomic_file.h"
#include "app/formats/scene_file.h"
#include "tests/app/process_util.h"
#include "tests/app/run_compare.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using testutil::ExpectSameResults;
using testutil::Read;
constexpr const char* kScene = testutil::kResumeScene;

std::string Dir(const std::string& name) { return testutil::TempRunDir("ratchet_simulate_", name); }
const std::string& StraightRun() { return testutil::StraightResumeRun("ratchet_simulate_"); }

TEST(Simulate, WritesTheRunDirectory) {
  const std::string d = StraightRun();
  for (const char* f : {"scene.resolved.yaml", "timeseries.csv", "cycles.csv", "summary.yaml",
                        "stages.csv"}) {
    EXPECT_TRUE(fs::exists(d + "/" + f)) << f;
  }
  EXPECT_FALSE(fs::exists(d + "/checkpoint.bin"));  // removed once the run is complete
  const std::string summary = Read(d + "/summary.yaml");
  for (const char* key : {"run:", "steps:", "wall_time_s:", "particles: 64", "steady:",
                          "first_cycle:", "resilient:", "M_R:", "zeta:", "permanent:",
                          "strain_rate:", "regime:", "hysteresis:"}) {
    EXPECT_THAT(summary, HasSubstr(key));
  }
  const std::string header = Read(d + "/timeseries.csv").substr(0, 200);
  for (const char* col : {"t", "cycle", "sigma1", "sigma2", "eps1", "eps2", "gamma",
                          "sliding_fraction", "kinetic_energy"}) {
    EXPECT_THAT(header, HasSubstr(col));
  }
  // cycles.csv: header + 8 cycles.
  std::istringstream cycles(Read(d + "/cycles.csv"));
  std::string line;
  int n = 0;
  while (std::getline(cycles, line)) ++n;
  EXPECT_EQ(n, 9);
}

TEST(Simulate, OptionalFieldOutputsAreWrittenOnlyWhenAsked) {
  EXPECT_FALSE(fs::exists(StraightRun() + "/particle_displacements.csv"));
  EXPECT_FALSE(fs::exists(StraightRun() + "/vtk"));
  biaxial::BiaxialDef d = ParseScene(kScene, "scene");
  d.stages[1].cycles = 2;
  d.output.particle_displacements = true;
  d.output.contact_displacements = true;
  d.output.mobilised_angle_histogram = true;
  d.output.vtk_every_cycles = 1;
  SimulateOptions o;
  o.out_dir = Dir("fields");
  o.quiet = true;
  ASSERT_TRUE(Simulate(d, o).completed);
  // Fig. 4: one row per grain.
  const std::string disp = Read(o.out_dir + "/particle_displacements.csv");
  EXPECT_EQ(std::count(disp.begin(), disp.end(), '\n'), 65);  // header + 64 grains
  EXPECT_THAT(disp, HasSubstr("id,x,y,radius,dx,dy,dphi"));
  // Fig. 3: material-point displacements relative to the contact point are opposite (their
  // midpoint is the reference), so s_i + s_j = 0 on every row.
  std::istringstream contacts(Read(o.out_dir + "/contact_displacements.csv"));
  std::string line;
  std::getline(contacts, line);
  EXPECT_EQ(line, "id_i,id_j,x,y,s_i_x,s_i_y,s_j_x,s_j_y");
  int rows = 0;
  while (std::getline(contacts, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    std::string c;
    while (std::getline(cells, c, ',')) v.push_back(std::stod(c));
    ASSERT_EQ(v.size(), 8u);
    EXPECT_NEAR(v[4] + v[6], 0.0, 1e-15);
    EXPECT_NEAR(v[5] + v[7], 0.0, 1e-15);
    ++rows;
  }
  EXPECT_GT(rows, 64);  // a dense packing has more contacts than grains
  // The mobilised-angle histogram counts every grain-grain contact once.
  std::istringstream hist(Read(o.out_dir + "/mobilised_angle.csv"));
  std::getline(hist, line);
  double fraction = 0;
  while (std::getline(hist, line)) fraction += std::stod(line.substr(line.rfind(',') + 1));
  EXPECT_NEAR(fraction, 1.0, 1e-12);
  // One VTK snapshot per cycle, with a point per grain.
  const std::string vtk = Read(o.out_dir + "/vtk/cycle_000002.vtk");
  EXPECT_THAT(vtk, HasSubstr("POINTS 64 double"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/vtk/cycle_000001.vtk"));
}

TEST(Simulate, RefusesToOverwriteARun) {
  SimulateOptions o;
  o.out_dir = StraightRun();
  o.quiet = true;
  EXPECT_THROW(Simulate(ParseScene(kScene, "scene"), o), CommandError);
}

TEST(Simulate, ResumeAfterAStopIsIdenticalToAStraightRun) {
  const std::string d = Dir("stopped");
  SimulateOptions o;
  o.out_dir = d;
  o.quiet = true;
  o.stop_after_checkpoints = 4;  // compression end and cycles 1-3
  EXPECT_FALSE(Simulate(ParseScene(kScene, "scene"), o).completed);
  EXPECT_TRUE(fs::exists(d + "/checkpoint.bin"));
  EXPECT_FALSE(fs::exists(d + "/summary.yaml"));
  o.stop_after_checkpoints = 0;
  o.resume = true;
  EXPECT_TRUE(Simulate(ParseScene(kScene, "scene"), o).completed);
  ExpectSameResults(StraightRun(), d);
  // Resuming a finished run does nothing.
  EXPECT_TRUE(Simulate(ParseScene(kScene, "scene"), o).already_done);
}

TEST(Simulate, ResumeRefusesADifferentScene) {
  const std::string d = Dir("other_scene");
  SimulateOptions o;
  o.out_dir = d;
  o.quiet = true;
  o.stop_after_checkpoints = 2;
  Simulate(ParseScene(kScene, "scene"), o);
  biaxial::BiaxialDef other = ParseScene(kScene, "scene");
  other.material.friction = 0.2;
  o.resume = true;
  o.stop_after_checkpoints = 0;
  EXPECT_THROW(Simulate(other, o), CommandError);
}

int RunBinary(const std::vector<std::string>& args, std::string* err) {
  return testutil::RunRatchet(args, Dir("stderr.txt"), err);
}

TEST(Simulate, KillMinus9ThenResumeIsIdenticalToAStraightRun) {
  const std::string d = Dir("killed");
  const std::string scene = Dir("kill_scene.yaml");
  rio::WriteFileAtomically(scene, kScene);
  // Kill as soon as the first cycle of the cyclic stage is complete (cycles.csv written).
  const testutil::KillOutcome k = testutil::RunRatchetAndKillWhen(
      {"simulate", scene, "--out", d, "--quiet"}, [&] { return fs::exists(d + "/cycles.csv"); });
  ASSERT_TRUE(k.killed) << "the run ended before it could be killed";
  ASSERT_TRUE(k.signalled) << "the run finished before the kill";
  ASSERT_FALSE(fs::exists(d + "/summary.yaml"));
  std::string err;
  ASSERT_EQ(RunBinary({"simulate", scene, "--out", d, "--resume", "--quiet"}, &err), 0) << err;
  ExpectSameResults(StraightRun(), d);
}

TEST(Simulate, BadSceneFailsWithFileLineAndKey) {
  const std::string scene = Dir("bad_scene.yaml");
  rio::WriteFileAtomically(scene, "material:\n  kn: 2e6\n  friction: -1\n  typo_key: 3\n");
  std::string err;
  EXPECT_NE(RunBinary({"simulate", scene, "--out", Dir("bad")}, &err), 0);
  EXPECT_THAT(err, HasSubstr("bad_scene.yaml:3:13: material.friction: must be in [0, 100], got -1"));
  EXPECT_THAT(err, HasSubstr("bad_scene.yaml:4:3: material: unknown key 'typo_key'"));
  EXPECT_FALSE(fs::exists(Dir("bad") + "/timeseries.csv"));
}

}  // namespace
}  // namespace app
