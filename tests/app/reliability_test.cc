// Fault tests of the run directory (issue 12): the directory lock, the checkpoint checksum (a
// flipped bit, a truncation, a checkpoint of another scene, an older format), SIGTERM/SIGINT
// then --resume identical to an uninterrupted run, a refused run leaving the directory as it
// found it, and results that cannot be measured never reported as a success.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <regex>

#include "app/io/command_error.h"
#include "app/io/atomic_file.h"
#include "app/run/run_lock.h"
#include "app/formats/scene_file.h"
#include "app/run/simulate.h"
#include "tests/app/process_util.h"
#include "tests/app/run_compare.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

using testutil::ExpectSameResults;
using testutil::Read;
constexpr const char* kScene = testutil::kResumeScene;

std::string Dir(const std::string& name) { return testutil::TempRunDir("ratchet_fault_", name); }
const std::string& StraightRun() { return testutil::StraightResumeRun("ratchet_fault_"); }

// A run stopped after `checkpoints` checkpoints, as a kill would leave it.
std::string Interrupted(const std::string& name, int checkpoints = 3) {
  const std::string d = Dir(name);
  SimulateOptions o;
  o.out_dir = d;
  o.quiet = true;
  o.stop_after_checkpoints = checkpoints;
  EXPECT_FALSE(Simulate(ParseScene(kScene, "scene"), o).completed);
  EXPECT_TRUE(fs::exists(d + "/checkpoint.bin"));
  return d;
}

std::string ResumeError(const std::string& d, const biaxial::BiaxialDef& def) {
  SimulateOptions o;
  o.out_dir = d;
  o.quiet = true;
  o.resume = true;
  try {
    Simulate(def, o);
  } catch (const CommandError& e) {
    return std::string(e.what()) + "\n" + e.details();
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
TEST(Checkpoint, AFlippedBitIsRefusedNamingTheFileAndNothingIsResumed) {
  const std::string d = Interrupted("flipped");
  const std::string ckpt = d + "/checkpoint.bin";
  std::string data = Read(ckpt);
  data[data.size() / 2] = static_cast<char>(data[data.size() / 2] ^ 0x10);
  rio::WriteFileAtomically(ckpt, data);
  const std::string cycles = Read(d + "/cycles.csv");
  const std::string err = ResumeError(d, ParseScene(kScene, "scene"));
  EXPECT_THAT(err, HasSubstr(ckpt));
  EXPECT_THAT(err, HasSubstr("CRC-32"));
  EXPECT_THAT(err, HasSubstr("not resumed"));
  EXPECT_EQ(Read(d + "/cycles.csv"), cycles);  // nothing was touched
  EXPECT_FALSE(fs::exists(d + "/summary.yaml"));
}

TEST(Checkpoint, ATruncationIsRefusedNamingTheFile) {
  const std::string d = Interrupted("truncated");
  const std::string ckpt = d + "/checkpoint.bin";
  const std::string data = Read(ckpt);
  for (std::size_t keep : {data.size() - 1, data.size() / 2, std::size_t{30}, std::size_t{3}}) {
    rio::WriteFileAtomically(ckpt, data.substr(0, keep));
    const std::string err = ResumeError(d, ParseScene(kScene, "scene"));
    EXPECT_THAT(err, HasSubstr(ckpt)) << keep;
    EXPECT_THAT(err, ::testing::AnyOf(HasSubstr("truncated"), HasSubstr("not a ratchet run")))
        << keep;
  }
}

TEST(Checkpoint, ACheckpointOfAnotherSceneIsRefusedNamingTheFile) {
  const std::string d = Interrupted("other_scene", 2);
  biaxial::BiaxialDef other = ParseScene(kScene, "scene");
  other.material.friction = 0.2;
  const std::string err = ResumeError(d, other);
  EXPECT_THAT(err, HasSubstr(d + "/checkpoint.bin: a checkpoint of another scene"));
  EXPECT_THAT(err, HasSubstr("scene.resolved.yaml"));
}

TEST(Checkpoint, AnOlderFormatOrAForeignFileIsRefused) {
  const std::string d = Interrupted("old_format", 2);
  const std::string ckpt = d + "/checkpoint.bin";
  rio::WriteFileAtomically(ckpt, std::string("ratchet-run-checkpoint-1\n") + std::string(64, '\0'));
  EXPECT_THAT(ResumeError(d, ParseScene(kScene, "scene")), HasSubstr("format 1"));
  rio::WriteFileAtomically(ckpt, "PK\x03\x04 a zip file");
  EXPECT_THAT(ResumeError(d, ParseScene(kScene, "scene")), HasSubstr("not a ratchet run checkpoint"));
}

TEST(Checkpoint, AnIntactCheckpointStillResumesIdentically) {
  const std::string d = Interrupted("intact");
  SimulateOptions o;
  o.out_dir = d;
  o.quiet = true;
  o.resume = true;
  EXPECT_TRUE(Simulate(ParseScene(kScene, "scene"), o).completed);
  ExpectSameResults(StraightRun(), d);
}

// ---------------------------------------------------------------------------------------------
TEST(DirLock, ASecondProcessIsRefusedNamingTheHolder) {
  const std::string d = Dir("locked");
  fs::create_directories(d);
  const std::string scene = Dir("lock_scene.yaml");
  rio::WriteFileAtomically(scene, kScene);
  std::string err;
  {
    const DirLock lock(d);
    EXPECT_TRUE(fs::exists(d + "/" + kLockFileName));
    EXPECT_NE(testutil::RunRatchet({"simulate", scene, "--out", d, "--quiet"}, Dir("lock_err"),
                                   &err),
              0);
    EXPECT_THAT(err, HasSubstr("is in use by another ratchet process (pid " +
                               std::to_string(getpid()) + ")"));
    EXPECT_FALSE(fs::exists(d + "/timeseries.csv"));
    EXPECT_FALSE(fs::exists(d + "/scene.resolved.yaml"));
    // In the same process the lock is re-entrant (simulate holds it and runs the fit).
    EXPECT_NO_THROW(DirLock again(d));
  }
  EXPECT_FALSE(fs::exists(d + "/" + kLockFileName));  // released and removed
}

TEST(DirLock, AMaterialFileBeingCalibratedIsLockedToo) {
  const std::string d = Dir("calibrate_lock");
  fs::create_directories(d);
  rio::WriteFileAtomically(d + "/t.csv",
                           "sigma3,sigma_d,M_R\n20,20,100\n40,60,150\n80,120,200\n20,60,120\n"
                           "40,20,130\n80,40,170\n");
  const std::string out = d + "/m.yaml";
  std::string err;
  {
    const DirLock lock = DirLock::ForFile(out);
    EXPECT_NE(testutil::RunRatchet({"calibrate", d + "/t.csv", "--model", "k-theta", "--units", "kPa", "--out", out},
                                   Dir("calibrate_err"), &err),
              0);
    EXPECT_THAT(err, HasSubstr(out + " is in use by another ratchet process (pid " +
                               std::to_string(getpid()) + ")"));
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_EQ(testutil::RunRatchet({"calibrate", d + "/t.csv", "--model", "k-theta", "--units", "kPa", "--out",
                                  out, "--quiet"},
                                 Dir("calibrate_err2"), &err),
            0)
      << err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(d + "/.m.yaml.ratchet.lock"));
}

TEST(DirLock, TwoResumesOfOneDirectoryCannotRunTogether) {
  const std::string d = Interrupted("two_resumes", 2);
  const std::string scene = Dir("two_scene.yaml");
  rio::WriteFileAtomically(scene, kScene);
  // The first resume is stopped (SIGKILL) while it runs; the second starts while it holds the
  // lock and must be refused; afterwards one resume finishes the run, identical to a straight one.
  std::string second_err;
  int second = -1;
  const testutil::KillOutcome k = testutil::RunRatchetAndKillWhen(
      {"simulate", scene, "--out", d, "--resume", "--quiet"},
      [&] {
        if (!fs::exists(d + "/" + kLockFileName)) return false;
        second = testutil::RunRatchet({"simulate", scene, "--out", d, "--resume", "--quiet"},
                                      Dir("second_err"), &second_err);
        return true;
      });
  ASSERT_TRUE(k.killed);
  if (k.signalled) {  // the first was still running when the second asked
    EXPECT_EQ(second, 1);
    EXPECT_THAT(second_err, HasSubstr("in use by another ratchet process"));
  }
  std::string err;
  ASSERT_EQ(testutil::RunRatchet({"simulate", scene, "--out", d, "--resume", "--quiet"},
                                 Dir("third_err"), &err),
            0)
      << err;
  ExpectSameResults(StraightRun(), d);
  for (const auto& e : fs::directory_iterator(d)) {
    EXPECT_THAT(e.path().filename().string(), Not(HasSubstr(".tmp.")));
  }
}

// ---------------------------------------------------------------------------------------------
void StopThenResume(int sig, int expected_status) {
  const std::string name = sig == SIGTERM ? "sigterm" : "sigint";
  const std::string d = Dir(name);
  const std::string scene = Dir(name + "_scene.yaml");
  const std::string err_path = Dir(name + "_err.txt");
  rio::WriteFileAtomically(scene, kScene);
  // The signal arrives in the middle of the cyclic stage (after cycle 2, between checkpoints).
  const testutil::KillOutcome k = testutil::RunRatchetAndKillWhen(
      {"simulate", scene, "--out", d, "--quiet"},
      [&] {
        return fs::exists(d + "/cycles.csv") &&
               Read(d + "/cycles.csv").find("\n2,") != std::string::npos;
      },
      std::chrono::seconds(120), sig, err_path);
  ASSERT_TRUE(k.killed) << "the run ended before the signal";
  EXPECT_FALSE(k.signalled) << "the signal killed the run instead of stopping it";
  EXPECT_EQ(k.exit_status, expected_status);
  const std::string err = Read(err_path);
  EXPECT_THAT(err, HasSubstr("interrupted by " + std::string(sig == SIGTERM ? "SIGTERM" : "SIGINT")));
  EXPECT_THAT(err, HasSubstr("ratchet simulate " + scene + " --out " + d + " --resume"));
  ASSERT_TRUE(fs::exists(d + "/checkpoint.bin"));
  EXPECT_FALSE(fs::exists(d + "/summary.yaml"));
  std::string resume_err;
  ASSERT_EQ(testutil::RunRatchet({"simulate", scene, "--out", d, "--resume", "--quiet"},
                                 Dir(name + "_resume_err"), &resume_err),
            0)
      << resume_err;
  ExpectSameResults(StraightRun(), d);
}

TEST(StopSignal, SigtermWritesACheckpointExits143AndTheResumeIsIdentical) {
  StopThenResume(SIGTERM, 143);
}

TEST(StopSignal, SigintWritesACheckpointExits130AndTheResumeIsIdentical) {
  StopThenResume(SIGINT, 130);
}

TEST(StopSignal, ASweepStopsItsRunningMemberAtACheckpointAndResumesIdentically) {
  const std::string base = Dir("sweep_signal");
  fs::create_directories(base);
  rio::WriteFileAtomically(base + "/scene.yaml", kScene);
  rio::WriteFileAtomically(base + "/sweep.yaml",
                           "name: stop\nbase: scene.yaml\naxes:\n  - key: material.friction\n"
                           "    values: [0.1, 0.2]\n");
  const std::string sweep = base + "/sweep.yaml";
  const std::string straight = base + "/straight", stopped = base + "/stopped";
  std::string err;
  ASSERT_EQ(testutil::RunRatchet({"sweep", sweep, "--out", straight, "--jobs", "1", "--quiet"},
                                 base + "/err1", &err),
            0)
      << err;
  const std::string first = stopped + "/members/m0000";
  const testutil::KillOutcome k = testutil::RunRatchetAndKillWhen(
      {"sweep", sweep, "--out", stopped, "--jobs", "1", "--quiet"},
      [&] {
        return fs::exists(first + "/cycles.csv") &&
               Read(first + "/cycles.csv").find("\n2,") != std::string::npos;
      },
      std::chrono::seconds(120), SIGTERM, base + "/err2");
  ASSERT_TRUE(k.killed);
  EXPECT_FALSE(k.signalled);
  EXPECT_EQ(k.exit_status, 143);
  EXPECT_THAT(Read(base + "/err2"), HasSubstr("--resume"));
  EXPECT_TRUE(fs::exists(first + "/checkpoint.bin"));
  EXPECT_THAT(Read(stopped + "/index.csv"), HasSubstr("interrupted"));
  EXPECT_FALSE(fs::exists(stopped + "/members/m0001/summary.yaml"));  // not started
  ASSERT_EQ(testutil::RunRatchet({"sweep", sweep, "--out", stopped, "--jobs", "1", "--quiet",
                                  "--resume"},
                                 base + "/err3", &err),
            0)
      << err;
  ExpectSameResults(straight + "/members/m0000", first);
  ExpectSameResults(straight + "/members/m0001", stopped + "/members/m0001");
}

// ---------------------------------------------------------------------------------------------
TEST(RefusedRun, LeavesTheDirectoryAsItFoundIt) {
  const std::string scene = Dir("missing_file_scene.yaml");
  const std::string text =
      std::regex_replace(std::string(kScene), std::regex("sample: \\{particles: 64\\}"),
                         "sample: {file: no_such_particles.csv}");
  rio::WriteFileAtomically(scene, text);
  // A directory that did not exist is not created.
  const std::string fresh = Dir("refused_fresh");
  std::string err;
  EXPECT_NE(testutil::RunRatchet({"simulate", scene, "--out", fresh}, Dir("refused_err"), &err), 0);
  EXPECT_THAT(err, HasSubstr("no_such_particles.csv"));
  EXPECT_FALSE(fs::exists(fresh));
  // An existing directory keeps what it held, and nothing else.
  const std::string existing = Dir("refused_existing");
  fs::create_directories(existing);
  rio::WriteFileAtomically(existing + "/notes.txt", "mine\n");
  EXPECT_NE(testutil::RunRatchet({"simulate", scene, "--out", existing}, Dir("refused_err2"), &err),
            0);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(existing)) left.push_back(e.path().filename());
  EXPECT_THAT(left, ::testing::ElementsAre("notes.txt"));
}

TEST(RefusedRun, AOneParticleFileIsRefused) {
  const std::string file = Dir("one_particle.csv");
  rio::WriteFileAtomically(file, "x,y,radius\n0.01,0.01,0.001\n");
  const std::string scene = Dir("one_particle_scene.yaml");
  rio::WriteFileAtomically(scene, "sample: {file: " + file + "}\n");
  std::string err;
  const std::string d = Dir("one_particle_run");
  EXPECT_NE(testutil::RunRatchet({"simulate", scene, "--out", d}, Dir("one_err"), &err), 0);
  EXPECT_THAT(err, HasSubstr(file + ": 1 particle(s); a sample needs at least 2"));
  EXPECT_FALSE(fs::exists(d));
}

// ---------------------------------------------------------------------------------------------
TEST(Incomplete, UnmeasurableResultsAreNullWithAReasonAndTheExitStatusSaysSo) {
  const std::string scene = Dir("short_scene.yaml");
  rio::WriteFileAtomically(scene, R"(
name: too-short
sample: {particles: 64}
loading:
  stages:
    - type: compression
      until: {max_time: 60}
    - {type: cyclic, dsigma: 0.2, period: 400, cycles: 2}
output: {samples_per_cycle: 40, plots: false}
)");
  const std::string d = Dir("short_run");
  std::string err;
  EXPECT_EQ(testutil::RunRatchet({"simulate", scene, "--out", d, "--quiet"}, Dir("short_err"), &err),
            kExitIncomplete)
      << err;
  EXPECT_THAT(err, HasSubstr("the run is incomplete"));
  EXPECT_THAT(err, HasSubstr("M_R: only 2 cycles"));
  const std::string summary = Read(d + "/summary.yaml");
  EXPECT_THAT(summary, Not(HasSubstr("nan")));
  EXPECT_THAT(summary, Not(HasSubstr("inf")));
  EXPECT_THAT(summary, HasSubstr("M_R: {value: ~, stderr: ~, reason: "));
  EXPECT_THAT(summary, HasSubstr("only 2 cycles"));
  // The compression ran out of max_time: every later result is marked unreliable.
  EXPECT_THAT(err, HasSubstr("results after stage compression are unreliable"));
  EXPECT_THAT(summary, HasSubstr("results after stage compression are unreliable"));
}

}  // namespace
}  // namespace app
