// `ratchet simulate` end to end: the run directory, refusing to overwrite, --resume after a
// stop and after kill -9 giving the same cycles.csv, timeseries.csv and summary.yaml (all but
// run.wall_time_s, which measures the machine), and bad scenes failing with file:line: key.
#include "app/run/simulate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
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

// A monotonic stage (docs/scenes.md, "Monotonic loading"): its columns in timeseries.csv (empty
// in the compression's rows), the `monotonic` block of summary.yaml with a value or a reason for
// every result, monotonic.png, and a resume from inside the stage identical to a straight run.
constexpr char kMonotonicScene[] = R"(
name: monotonic-test
sample: {particles: 64}
loading:
  stages:
    - type: compression
    - {type: monotonic, strain_rate: 8e-6, axial_strain: 0.02, samples: 200}
output: {plots: false}
)";

TEST(Simulate, AMonotonicRunWritesItsColumnsAndSummaryAndResumesIdentically) {
  SimulateOptions o;
  o.out_dir = Dir("monotonic_straight");
  o.quiet = true;
  const SimulateOutcome straight = Simulate(ParseScene(kMonotonicScene, "scene"), o);
  ASSERT_TRUE(straight.completed);
  std::istringstream ts(Read(o.out_dir + "/timeseries.csv"));
  std::string header, first, line, last;
  std::getline(ts, header);
  std::getline(ts, first);
  while (std::getline(ts, line)) last = line;
  EXPECT_THAT(header,
              HasSubstr("solid_fraction,eps_a,eps_v,q,p,friction_angle,inertial_number,sequence"));
  EXPECT_THAT(first, ::testing::EndsWith(",,,,,,,"));  // a compression row
  // A monotonic row: its six cells written, the protocol stage's sequence empty.
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), 18);
  EXPECT_THAT(last, ::testing::EndsWith(","));
  EXPECT_THAT(last, ::testing::Not(::testing::EndsWith(",,")));
  const std::string summary = Read(o.out_dir + "/summary.yaml");
  const YAML::Node root = YAML::Load(summary);
  const YAML::Node m = root["monotonic"];
  ASSERT_TRUE(m.IsMap()) << summary;
  EXPECT_NEAR(m["axial_strain"].as<double>(), 0.02, 1e-9);
  // 50,250 steps (a ramp of 500 adds 250): every 251 steps, the end, and every 25 up to 502.
  EXPECT_EQ(m["samples"].as<int>(), 1 + 200 + 1 + 20);
  EXPECT_LT(m["inertial_number_max"].as<double>(), 1e-3);
  EXPECT_EQ(m["max_inertial_number"].as<double>(), 1e-3);
  for (const char* key : {"friction_angle_peak", "axial_strain_at_peak", "q_peak", "E50"}) {
    ASSERT_TRUE(m[key].IsDefined()) << key;
    if (m[key].IsNull()) {
      EXPECT_TRUE(m[std::string(key) + "_reason"].IsDefined()) << key;
    }
  }
  for (const char* key : {"friction_angle_residual", "initial_modulus", "dilatancy_angle_peak",
                          "dilatancy_angle_residual"}) {
    ASSERT_TRUE(m[key].IsMap()) << key;
    if (m[key]["value"].IsNull()) {
      EXPECT_TRUE(m[key]["reason"].IsDefined()) << key;
    }
  }
  // A random packing at mu = 0.1: a friction angle of the order of 15 deg (docs/scenes.md).
  if (!m["friction_angle_peak"].IsNull()) {
    EXPECT_GT(m["friction_angle_peak"].as<double>(), 5.0);
    EXPECT_LT(m["friction_angle_peak"].as<double>(), 35.0);
  }
  EXPECT_GT(m["initial_modulus"]["value"].as<double>(), 0.0);
  // The scene does not cycle: the cyclic results are null, but not counted as unmeasured.
  for (const std::string& u : straight.unmeasured) EXPECT_EQ(u.rfind("monotonic.", 0), 0u) << u;

  // Stopped inside the stage (compression end, then two tenths of it) and resumed.
  SimulateOptions r = o;
  r.out_dir = Dir("monotonic_resumed");
  r.stop_after_checkpoints = 3;
  EXPECT_FALSE(Simulate(ParseScene(kMonotonicScene, "scene"), r).completed);
  r.stop_after_checkpoints = 0;
  r.resume = true;
  EXPECT_TRUE(Simulate(ParseScene(kMonotonicScene, "scene"), r).completed);
  ExpectSameResults(o.out_dir, r.out_dir);
}

// The default scene run into `d` and stopped after its second checkpoint; returns the options
// that resume it.
SimulateOptions InterruptedRun(const std::string& d) {
  SimulateOptions o;
  o.out_dir = d;
  o.quiet = true;
  o.stop_after_checkpoints = 2;
  Simulate(ParseScene(kScene, "scene"), o);
  o.resume = true;
  o.stop_after_checkpoints = 0;
  return o;
}

TEST(Simulate, ResumeRefusesADifferentScene) {
  const SimulateOptions o = InterruptedRun(Dir("other_scene"));
  biaxial::BiaxialDef other = ParseScene(kScene, "scene");
  other.material.friction = 0.2;
  EXPECT_THROW(Simulate(other, o), CommandError);
}

// A run interrupted by a version of ratchet that wrote other timeseries.csv columns (here: the
// header of before the protocol stage's `sequence` column) is refused, naming the file, and
// left as it was, rather than continued with rows of another shape.
TEST(Simulate, ResumeRefusesATimeseriesWithOtherColumns) {
  const std::string d = Dir("old_columns");
  const SimulateOptions o = InterruptedRun(d);
  std::string text = Read(d + "/timeseries.csv");
  const std::size_t eol = text.find('\n');
  ASSERT_EQ(text.substr(eol - 9, 9), ",sequence");
  text.erase(eol - 9, 9);
  { std::ofstream(d + "/timeseries.csv", std::ios::binary) << text; }
  try {
    Simulate(ParseScene(kScene, "scene"), o);
    ADD_FAILURE() << "resumed a timeseries.csv of other columns";
  } catch (const CommandError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr(d + "/timeseries.csv"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("other columns"));
  }
  EXPECT_EQ(Read(d + "/timeseries.csv"), text);
  EXPECT_TRUE(fs::exists(d + "/checkpoint.bin"));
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
