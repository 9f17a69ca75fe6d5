// The protocol stage of the biaxial lab (dem/biaxial/protocol_stage.h): the haversine targets in
// closed form, the resilient modulus of a square lattice of Hooke disks (known exactly, the same
// in every sequence), the stresses each sequence applies, bit-identical resume inside the stage
// and the T 307 termination beyond a permanent strain.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "dem/biaxial/driver.h"
#include "tests/dem/biaxial/stop_at_checkpoint.h"
#include "dem/biaxial/protocol_stage.h"

namespace biaxial {
namespace {

namespace fs = std::filesystem;

// A small table in kPa: two confinements, the first state repeated last (symmetry), contact
// stress 10 % of the maximum axial stress as T 307 keeps it.
ProtocolStageDef SmallTable() {
  ProtocolStageDef p;
  p.name = "test table";
  p.source = "test";
  p.unit = "kPa";
  p.rows = {{0, 100.0, 100.0, 90.0, 10.0, 500},
            {1, 50.0, 50.0, 45.0, 5.0, 100},
            {2, 100.0, 100.0, 90.0, 10.0, 100},
            {3, 50.0, 50.0, 45.0, 5.0, 100}};
  p.stress_scale = 100.0;  // 100 kPa is P0
  p.pulse = 400.0;
  p.cycles_per_sequence = 5;
  return p;
}

TEST(ProtocolStage, TheTargetsAreAHaversinePulseOnTheContactStressThenARest) {
  ProtocolStageDef p = SmallTable();
  const ProtocolRowDef& r = p.rows[1];  // sigma3 0.5, contact 0.05, cyclic 0.45 [P0]
  const ProtocolSteps s{100, 25};
  // At a quarter of the pulse sin^2(pi/4) = 1/2, at its middle 1, at its end 0.
  EXPECT_DOUBLE_EQ(CycleTargets(p, r, s, 24).sigma2, 0.55 + 0.45 * 0.5);
  EXPECT_DOUBLE_EQ(CycleTargets(p, r, s, 49).sigma2, 0.55 + 0.45);
  EXPECT_NEAR(CycleTargets(p, r, s, 99).sigma2, 0.55, 1e-15);
  EXPECT_DOUBLE_EQ(CycleTargets(p, r, s, 110).sigma2, 0.55);  // the rest
  EXPECT_DOUBLE_EQ(CycleTargets(p, r, s, 49).sigma1, 0.5);
  EXPECT_DOUBLE_EQ(RestTargets(p, nullptr).sigma2, 1.0);  // before the first row: P0
  // The default rest is a quarter of the pulse; the cap keeps the smaller count.
  EXPECT_DOUBLE_EQ(p.Rest(), 100.0);
  EXPECT_EQ(p.CyclesRun(p.rows[0]), 5);
  p.cycles_per_sequence = 0;
  EXPECT_EQ(p.CyclesRun(p.rows[0]), 500);
}

TEST(ProtocolStage, AScaleMissingOrTooFewCyclesAreRefused) {
  BiaxialDef d = DefaultBiaxial();
  d.stages[1].kind = StageKind::kProtocol;
  d.stages[1].protocol = SmallTable();
  EXPECT_TRUE(d.Validate().empty()) << d.Validate().front();
  d.stages[1].protocol.stress_scale = 0;
  ASSERT_FALSE(d.Validate().empty());
  EXPECT_EQ(d.Validate().front().rfind("loading.stages[1].stress_scale: must be > 0", 0), 0u)
      << d.Validate().front();
  d.stages[1].protocol = SmallTable();
  d.stages[1].protocol.cycles_per_sequence = 3;  // T 307's M_R averages the last 5
  ASSERT_EQ(d.Validate().size(), 1u);
  EXPECT_NE(d.Validate().front().find("cycles_per_sequence"), std::string::npos);
  d.stages[1].protocol = SmallTable();
  d.stages[1].protocol.stress_scale = 0.01;  // 200 kPa -> 2e4 P0 = 2 k_n
  ASSERT_EQ(d.Validate().size(), 1u);
  EXPECT_NE(d.Validate().front().find("raise stress_scale"), std::string::npos);
}

constexpr double kR = 1e-3;

TEST(ProtocolStage, TheModulusOfASquareLatticeIsThatOfItsSpringColumnsInEverySequence) {
  // m columns of n Hooke disks between the walls (tests/dem/biaxial/monotonic_test.cc): each
  // column is n + 1 springs k_n in series and nothing else moves, so
  //   d sigma_2 / d eps_a = m k_n H0 / ((n + 1) W)   exactly, whatever sigma3 and the preload;
  // M_R = sigma_d / eps_r of every cycle is that modulus, the same in every sequence.
  const int m = 4, n = 6;
  const std::string path =
      (fs::temp_directory_path() / ("ratchet_proto_lattice_" + std::to_string(::getpid()) + ".csv"))
          .string();
  {
    std::ofstream out(path);
    out.precision(17);
    out << "x,y,radius\n";
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) out << kR + 2 * kR * i << ',' << kR + 2 * kR * j << ',' << kR << '\n';
    }
  }
  BiaxialDef d = DefaultBiaxial();
  d.sample.particle_file = path;
  d.sample.mean_radius = kR;
  d.material.normal_law = dem::NormalLaw::kHooke;
  d.material.friction = 0.5;
  d.material.normal_damping_time = 20;
  d.material.tangential_damping_time = 20;
  d.material.wall_damping_time = 20;
  d.stages[1].kind = StageKind::kProtocol;
  d.stages[1].protocol = SmallTable();
  // Quasi-static for the lattice to 2e-3 (at 400 t_s its modulus is off by 0.7 %).
  d.stages[1].protocol.pulse = 2000.0;
  ASSERT_TRUE(d.Validate().empty()) << d.Validate().front();
  BiaxialTest test(d);
  ASSERT_TRUE(test.Run(nullptr));
  std::remove(path.c_str());
  const auto& cycles = test.protocol_cycles();
  ASSERT_EQ(cycles.size(), 20u);
  const double W = test.Lx();
  const double H0 = test.Ly() / (1.0 - cycles.back().eps_p);
  const double closed_form = m * H0 / ((n + 1) * W) / d.p0_over_kn;  // [P0]
  const auto seqs = ReduceProtocolCycles(cycles, 5);
  ASSERT_EQ(seqs.size(), 4u);
  for (const ProtocolSequenceResult& s : seqs) {
    EXPECT_EQ(s.cycles, 5);
    EXPECT_NEAR(s.M_R / closed_form, 1.0, 2e-3) << "sequence " << s.sequence;
  }
  // The same stress state in sequences 1 and 3 gives the same modulus.
  EXPECT_NEAR(seqs[1].M_R / seqs[3].M_R, 1.0, 1e-4);
  // A linear lattice keeps no permanent strain from one visit of a state to the next.
  EXPECT_NEAR(cycles[9].eps_p, cycles[19].eps_p, 1e-9);
}

// A random packing of 64 disks (the default material) through the small table.
BiaxialDef PackingScene() {
  BiaxialDef d = DefaultBiaxial();
  d.sample.particles = 64;
  d.stages[1].kind = StageKind::kProtocol;
  d.stages[1].name = "protocol";
  d.stages[1].protocol = SmallTable();
  d.stages[1].protocol.pulse = 1000.0;
  d.output.checkpoint_every_cycles = 4;
  return d;
}

TEST(ProtocolStage, EachSequenceGetsItsStressesWithinTheServosTolerance) {
  const BiaxialDef d = PackingScene();
  ASSERT_TRUE(d.Validate().empty()) << d.Validate().front();
  BiaxialTest test(d);
  ASSERT_TRUE(test.Run(nullptr));
  const auto& cycles = test.protocol_cycles();
  ASSERT_EQ(cycles.size(), 20u);
  // The first conditioning cycle seats the loose-ish packing under its new stresses (measured:
  // sigma3 1.3 % high, the pulse 8 % low, as the sample compacts through it); that is what T 307's
  // conditioning is for. Every later cycle gets its stresses within the tolerances below.
  EXPECT_EQ(cycles[0].sequence, 0);
  for (std::size_t k = 1; k < cycles.size(); ++k) {
    const ProtocolCycle& c = cycles[k];
    // The confining stress: the lateral servo holds it within 1 % on the mean of the cycle,
    // the deviator pulse within the table's own 5 % (data/protocols: tolerance.relative).
    EXPECT_NEAR(c.sigma3 / c.sigma3_target, 1.0, 1e-2) << "sequence " << c.sequence;
    EXPECT_NEAR(c.sigma_d / c.sigma_d_target, 1.0, 0.05) << "sequence " << c.sequence;
    EXPECT_GT(c.eps_r, 0.0);
  }
  EXPECT_EQ(test.stage_ends().back().ended, "protocol done");
}

TEST(ProtocolStage, ACheckpointInsideTheStageResumesBitForBit) {
  BiaxialDef d = PackingScene();
  d.stages[1].protocol.pulse = 200.0;
  BiaxialTest straight(d);
  ASSERT_TRUE(straight.Run(nullptr));
  using Stop = testing::StopAtCheckpoint;
  // Checkpoints: the compression's end, then every 4 cycles of the protocol stage.
  for (int after : {2, 3}) {
    BiaxialTest first(d);
    Stop stop(after);
    ASSERT_FALSE(first.Run(&stop));
    EXPECT_EQ(first.current_stage(), 1);
    EXPECT_EQ(first.protocol_cycles().size(), 4u * static_cast<std::size_t>(after - 1));
    BiaxialTest resumed(d);
    resumed.Restore(stop.blob);
    ASSERT_TRUE(resumed.Run(nullptr));
    EXPECT_EQ(resumed.StateHash(), straight.StateHash()) << "stopped after checkpoint " << after;
    ASSERT_EQ(resumed.protocol_cycles().size(), straight.protocol_cycles().size());
    for (std::size_t k = 0; k < straight.protocol_cycles().size(); ++k) {
      EXPECT_EQ(resumed.protocol_cycles()[k].eps_r, straight.protocol_cycles()[k].eps_r);
      EXPECT_EQ(resumed.protocol_cycles()[k].sigma_d, straight.protocol_cycles()[k].sigma_d);
    }
  }
}

TEST(ProtocolStage, APermanentStrainBeyondTheLimitEndsTheTestAtTheEndOfTheCycle) {
  BiaxialDef d = PackingScene();
  d.stages[1].protocol.pulse = 200.0;
  BiaxialTest reference(d);
  ASSERT_TRUE(reference.Run(nullptr));
  const std::vector<ProtocolCycle> all = reference.protocol_cycles();
  ASSERT_EQ(all.size(), 20u);
  // A limit that the permanent strain passes within the run: that of its 5th cycle. The test
  // ends at the end of the first cycle above it, with the same records up to there.
  const double limit = all[4].eps_p;
  std::size_t first_above = 0;
  while (first_above < all.size() && !(all[first_above].eps_p > limit)) ++first_above;
  ASSERT_LT(first_above, all.size()) << "the packing did not compact past its 5th cycle";
  d.stages[1].protocol.max_permanent_strain = limit;
  StageDef hold;
  hold.kind = StageKind::kHold;
  hold.duration = 100;
  d.stages.push_back(hold);  // the run goes on after the terminated stage
  BiaxialTest test(d);
  ASSERT_TRUE(test.Run(nullptr));
  const auto& cycles = test.protocol_cycles();
  ASSERT_EQ(cycles.size(), first_above + 1);
  for (std::size_t k = 0; k < cycles.size(); ++k) EXPECT_EQ(cycles[k].eps_p, all[k].eps_p);
  ASSERT_EQ(test.stage_ends().size(), 3u);
  EXPECT_EQ(test.stage_ends()[1].ended.rfind("terminated: permanent axial strain", 0), 0u)
      << test.stage_ends()[1].ended;
  // A sample that flows within a pulse (a limit far below its first cycle's compaction) is
  // stopped at once, at twice the limit.
  d.stages[1].protocol.max_permanent_strain = 1e-7;
  BiaxialTest flowing(d);
  ASSERT_TRUE(flowing.Run(nullptr));
  EXPECT_TRUE(flowing.protocol_cycles().empty());
  EXPECT_NE(flowing.stage_ends()[1].ended.find("above twice max_permanent_strain"),
            std::string::npos)
      << flowing.stage_ends()[1].ended;
}

}  // namespace
}  // namespace biaxial
