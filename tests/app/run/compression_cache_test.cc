// Shared compressions (app/run/compression_cache.h): the key holds what the packing depends on
// and nothing else; a sweep over cyclic-stage keys compresses once and every member's outputs
// are those of the member run alone, bit for bit; members that differ before the first
// loading stage do not share; a corrupt entry is refused with a message naming it and
// computed again; an interrupted sweep resumes from its members' checkpoints and the cache.
#include "app/run/compression_cache.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/formats/scene_file.h"
#include "app/io/atomic_file.h"
#include "app/run/simulate.h"
#include "app/sweep/definition.h"
#include "app/sweep/sweep.h"
#include "tests/app/run_compare.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The scene of the resume tests: 64 disks, a compression and 8 short cycles.
constexpr const char* kScene = testutil::kResumeScene;

biaxial::BiaxialDef Scene() { return ParseScene(kScene, "scene"); }

std::string Key(const biaxial::BiaxialDef& d) { return SharedCompressionKey(d).value().hex; }

// A sweep over `axis` (a key and its YAML values) of kScene, in a fresh directory.
SweepDef Sweep(const std::string& dir, const std::string& axis_key, const std::string& values) {
  fs::create_directories(dir);
  rio::WriteFileAtomically(dir + "/base.yaml", kScene);
  return ParseSweep("name: shared\nbase: base.yaml\naxes:\n  - key: " + axis_key +
                        "\n    values: " + values + "\n",
                    "sweep.yaml", dir);
}

SweepResult RunShared(const SweepDef& def, const std::string& out, bool resume = false,
                      bool share = true) {
  SweepOptions o;
  o.out_dir = out;
  o.jobs = 2;
  o.resume = resume;
  o.quiet = true;
  o.share_compressions = share;
  return RunSweep(def, o);
}

// The member run alone (no cache) into TEMP/.../solo/<id>.
std::string Solo(const SweepMember& m, const std::string& root) {
  SimulateOptions o;
  o.out_dir = root + "/solo/" + m.id;
  o.quiet = true;
  fs::remove_all(o.out_dir);
  EXPECT_TRUE(Simulate(*m.def, o).completed);
  return o.out_dir;
}

std::vector<std::string> Entries(const std::string& cache) {
  std::vector<std::string> bins;
  for (const auto& e : fs::directory_iterator(cache)) {
    if (e.path().extension() == ".bin") bins.push_back(e.path().filename().string());
  }
  return bins;
}

void ExpectEveryMemberIsItsSoloRun(const SweepDef& def, const std::string& root) {
  for (const SweepMember& m : def.members) {
    testutil::ExpectSameResults(root + "/out/members/" + m.id, Solo(m, root));
  }
}

bool Computed(const std::string& member_dir) {
  const std::string y = testutil::Read(member_dir + "/compression_cache.yaml");
  return y.find("computed: true") != std::string::npos;
}

// ---------------------------------------------------------------- the key

TEST(SharedCompressionKey, IgnoresTheCyclicStagesTheOutputsAndTheNames) {
  const biaxial::BiaxialDef a = Scene();
  for (auto change : std::vector<void (*)(biaxial::BiaxialDef*)>{
           [](biaxial::BiaxialDef* d) { d->stages[1].dsigma = 0.3; },
           [](biaxial::BiaxialDef* d) { d->stages[1].period = 500; },
           [](biaxial::BiaxialDef* d) { d->stages[1].cycles = 20; },
           [](biaxial::BiaxialDef* d) { d->stages.push_back(d->stages[1]); },
           [](biaxial::BiaxialDef* d) { d->output.samples_per_cycle = 50; },
           [](biaxial::BiaxialDef* d) { d->output.checkpoint_every_cycles = 3; },
           [](biaxial::BiaxialDef* d) { d->output.plots = true; },
           [](biaxial::BiaxialDef* d) { d->analysis.min_steady_cycles = 7; },
           [](biaxial::BiaxialDef* d) { d->name = "other"; },
           [](biaxial::BiaxialDef* d) { d->stages[0].name = "squeeze"; },
           // bit-identical at any thread count (tests/dem/threads_test.cc)
           [](biaxial::BiaxialDef* d) { d->numerics.threads = 2; },
           // the entry records the time step it was saved at (BiaxialTest::RestoreSavedAt)
           [](biaxial::BiaxialDef* d) { d->stages[1].dt = 0.04; },
           // a loading stage that names the compression's own integrator switches nothing
           [](biaxial::BiaxialDef* d) { d->stages[1].integrator = dem::IntegratorType::kGear5; }}) {
    biaxial::BiaxialDef b = a;
    change(&b);
    EXPECT_EQ(Key(a), Key(b)) << ResolvedSceneYaml(b);
  }
}

TEST(SharedCompressionKey, ChangesWithEverythingTheCompressionDependsOn) {
  const biaxial::BiaxialDef a = Scene();
  for (auto change : std::vector<void (*)(biaxial::BiaxialDef*)>{
           [](biaxial::BiaxialDef* d) { d->seed = 2; },
           [](biaxial::BiaxialDef* d) { d->p0_over_kn = 2e-4; },
           [](biaxial::BiaxialDef* d) { d->sample.particles = 37; },
           [](biaxial::BiaxialDef* d) { d->material.friction = 0.2; },
           [](biaxial::BiaxialDef* d) { d->material.kt_over_kn = 0.5; },
           [](biaxial::BiaxialDef* d) { d->numerics.dt = 0.04; },
           [](biaxial::BiaxialDef* d) { d->numerics.integrator = dem::IntegratorType::kVelocityVerlet; },
           [](biaxial::BiaxialDef* d) { d->walls.damping_time = 50; },
           [](biaxial::BiaxialDef* d) { d->stages[0].until.check_every = 20; },
           [](biaxial::BiaxialDef* d) { d->stages[0].ramp_time = 100; },
           // the rows of timeseries.csv during the compression, and its health checks
           [](biaxial::BiaxialDef* d) { d->output.sample_interval = 5; },
           // the state is saved after the switch to the loading stage's integrator
           [](biaxial::BiaxialDef* d) {
             d->stages[1].integrator = dem::IntegratorType::kVelocityVerlet;
           }}) {
    biaxial::BiaxialDef b = a;
    change(&b);
    EXPECT_NE(Key(a), Key(b)) << ResolvedSceneYaml(b);
  }
}

TEST(SharedCompressionKey, NoneWithoutAStageBeforeTheLoadingOrWithoutLoading) {
  biaxial::BiaxialDef d = Scene();
  d.stages.erase(d.stages.begin());  // cyclic only
  EXPECT_FALSE(SharedCompressionKey(d));
  d = Scene();
  d.stages.pop_back();  // compression only
  EXPECT_FALSE(SharedCompressionKey(d));
  d = Scene();
  biaxial::StageDef hold;
  hold.kind = biaxial::StageKind::kHold;
  d.stages.insert(d.stages.begin() + 1, hold);  // compression, hold, cyclic: both shared
  EXPECT_EQ(SharedCompressionKey(d)->stages, 2u);
}

// ---------------------------------------------------------------- the state

TEST(SharedCompression, ATestStartedFromTheEntryEndsInTheStateOfTheStraightRun) {
  const std::string root = testutil::TempRunDir("ratchet_shared_", "state");
  const biaxial::BiaxialDef d = Scene();
  biaxial::BiaxialTest straight(d);
  ASSERT_TRUE(straight.Run(nullptr));
  for (bool computed : {true, false}) {  // computed now, then read back
    biaxial::BiaxialTest test(d);
    const auto s = StartFromSharedCompression(d, *SharedCompressionKey(d), root, false, &test);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->computed, computed);
    EXPECT_EQ(test.current_stage(), 1);
    ASSERT_TRUE(test.Run(nullptr));
    EXPECT_EQ(test.StateHash(), straight.StateHash());
  }
  // A run of another cyclic time step restores the same entry (saved at the first run's).
  biaxial::BiaxialDef other = d;
  other.stages[1].dt = 0.04;
  biaxial::BiaxialTest other_straight(other);
  ASSERT_TRUE(other_straight.Run(nullptr));
  biaxial::BiaxialTest test(other);
  const auto s = StartFromSharedCompression(other, *SharedCompressionKey(other), root, false, &test);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->computed);
  ASSERT_TRUE(test.Run(nullptr));
  EXPECT_EQ(test.StateHash(), other_straight.StateHash());
  EXPECT_NE(test.StateHash(), straight.StateHash());
  // A run that cycles the same packing with Verlet has its own entry, and ends as alone.
  biaxial::BiaxialDef verlet = d;
  verlet.stages[1].integrator = dem::IntegratorType::kVelocityVerlet;
  verlet.stages[1].dt = 0.1;
  biaxial::BiaxialTest verlet_straight(verlet);
  ASSERT_TRUE(verlet_straight.Run(nullptr));
  for (bool computed : {true, false}) {
    biaxial::BiaxialTest t(verlet);
    const auto v = StartFromSharedCompression(verlet, *SharedCompressionKey(verlet), root, false, &t);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->computed, computed);
    ASSERT_TRUE(t.Run(nullptr));
    EXPECT_EQ(t.StateHash(), verlet_straight.StateHash());
  }
}

// ---------------------------------------------------------------- in a sweep

TEST(SharedCompression, ASweepOverACyclicKeyCompressesOnceAndEveryMemberIsItsSoloRun) {
  const std::string root = testutil::TempRunDir("ratchet_shared_", "cyclic");
  const SweepDef def = Sweep(root, "loading.stages[1].dsigma", "[0.15, 0.2, 0.25]");
  const SweepResult r = RunShared(def, root + "/out");
  ASSERT_TRUE(r.failed.empty());
  EXPECT_EQ(Entries(root + "/out/compressions").size(), 1u);
  int computed = 0;
  for (const SweepMember& m : def.members) {
    const std::string dir = root + "/out/members/" + m.id;
    computed += Computed(dir);
    EXPECT_THAT(testutil::Read(dir + "/compression_cache.yaml"),
                HasSubstr("key: " + Key(*m.def)));
    testutil::ExpectSameResults(dir, Solo(m, root));
  }
  EXPECT_EQ(computed, 1);
}

TEST(SharedCompression, MembersOfAnotherCyclicTimeStepShareThePackingBitForBit) {
  const std::string root = testutil::TempRunDir("ratchet_shared_", "dt");
  const SweepDef def = Sweep(root, "loading.stages[1].dt", "[0.03, 0.04]");
  ASSERT_TRUE(RunShared(def, root + "/out").failed.empty());
  EXPECT_EQ(Entries(root + "/out/compressions").size(), 1u);
  EXPECT_NE(Computed(root + "/out/members/m0000"), Computed(root + "/out/members/m0001"));
  ExpectEveryMemberIsItsSoloRun(def, root);
}

TEST(SharedCompression, MembersThatDifferBeforeTheLoadingDoNotShare) {
  const std::string root = testutil::TempRunDir("ratchet_shared_", "friction");
  const SweepDef def = Sweep(root, "material.friction", "[0.1, 0.2]");
  ASSERT_TRUE(RunShared(def, root + "/out").failed.empty());
  EXPECT_EQ(Entries(root + "/out/compressions").size(), 2u);
  for (const SweepMember& m : def.members) {
    EXPECT_TRUE(Computed(root + "/out/members/" + m.id));
  }
  testutil::ExpectSameResults(root + "/out/members/m0001", Solo(def.members[1], root));
}

TEST(SharedCompression, ACorruptEntryIsRefusedNamingItAndComputedAgain) {
  const std::string root = testutil::TempRunDir("ratchet_shared_", "corrupt");
  const SweepDef def = Sweep(root, "loading.stages[1].dsigma", "[0.15, 0.2]");
  ASSERT_TRUE(RunShared(def, root + "/out").failed.empty());
  const std::string entry = root + "/out/compressions/" + Key(*def.members[0].def) + ".bin";
  for (const char* damage : {"flip", "truncate"}) {
    std::string bytes = testutil::Read(entry);
    if (std::string(damage) == "flip") {
      bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
    } else {
      bytes.resize(bytes.size() - 100);
    }
    rio::WriteFileAtomically(entry, bytes);
    fs::remove_all(root + "/out/members/m0001");  // to be run again
    ::testing::internal::CaptureStderr();
    const SweepResult r = RunShared(def, root + "/out", /*resume=*/true);
    const std::string err = ::testing::internal::GetCapturedStderr();
    ASSERT_TRUE(r.failed.empty()) << damage;
    EXPECT_THAT(err, HasSubstr("ratchet: warning: " + entry + ": unusable shared compression ("))
        << damage;
    EXPECT_THAT(err, HasSubstr(std::string(damage) == "flip" ? "CRC-32" : "truncated")) << damage;
    EXPECT_THAT(err, HasSubstr("computing it again"));
    EXPECT_TRUE(Computed(root + "/out/members/m0001")) << damage;
    testutil::ExpectSameResults(root + "/out/members/m0001", Solo(def.members[1], root));
    EXPECT_NE(testutil::Read(entry), bytes);  // rebuilt
  }
}

TEST(SharedCompression, AnInterruptedSweepResumesFromItsCheckpointsAndTheCache) {
  const std::string root = testutil::TempRunDir("ratchet_shared_", "resume");
  const SweepDef def = Sweep(root, "loading.stages[1].dsigma", "[0.15, 0.2]");
  // m0000 started from the shared compression and stopped two checkpoints later (a kill); m0001
  // never started.
  SimulateOptions o;
  o.out_dir = root + "/out/members/m0000";
  o.quiet = true;
  o.compression_cache = root + "/out/compressions";
  o.stop_after_checkpoints = 2;
  ASSERT_FALSE(Simulate(*def.members[0].def, o).completed);
  ASSERT_TRUE(fs::exists(o.out_dir + "/checkpoint.bin"));
  ASSERT_TRUE(RunShared(def, root + "/out", /*resume=*/true).failed.empty());
  EXPECT_EQ(Entries(root + "/out/compressions").size(), 1u);
  EXPECT_TRUE(Computed(root + "/out/members/m0000"));
  EXPECT_FALSE(Computed(root + "/out/members/m0001"));
  ExpectEveryMemberIsItsSoloRun(def, root);
}

TEST(SharedCompression, ASweepCanTurnItOff) {
  const std::string root = testutil::TempRunDir("ratchet_shared_", "off");
  const SweepDef def = Sweep(root, "loading.stages[1].dsigma", "[0.15, 0.2]");
  ASSERT_TRUE(RunShared(def, root + "/out", false, /*share=*/false).failed.empty());
  EXPECT_FALSE(fs::exists(root + "/out/compressions"));
  EXPECT_FALSE(fs::exists(root + "/out/members/m0000/compression_cache.yaml"));
}

}  // namespace
}  // namespace app
