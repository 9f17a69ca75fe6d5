// `ratchet study stability` (issue 7): the guards fire on cases built for them, the dt limit
// estimate against the measured blow-up dt, scale invariance under k_n, and the command itself.
#include "app/study/stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dem/biaxial/driver.h"

namespace app {
namespace {

biaxial::BiaxialDef Small(int n) {
  biaxial::BiaxialDef d = biaxial::DefaultBiaxial();
  d.sample.particles = n;
  d.stages[0].until.max_time = 2.0e4;
  d.stages[1].period = 200.0;
  d.stages[1].cycles = 2;
  d.output.samples_per_cycle = 20;
  return d;
}

std::string RunErrorOf(const biaxial::BiaxialDef& d) {
  biaxial::BiaxialTest test(d);
  try {
    test.Run(nullptr);
  } catch (const biaxial::RunError& e) {
    return e.what();
  }
  return "";
}

// A fixed-time compression: criteria that never hold, ended by max_time.
biaxial::BiaxialDef FixedCompression(int n, double time_ts) {
  biaxial::BiaxialDef d = Small(n);
  d.stages.resize(1);
  d.stages[0].until.kinetic_energy_ratio = 0;
  d.stages[0].until.max_time = time_ts;
  return d;
}

TEST(StudyStability, ValidateRefusesJustAboveTheLimitAndAcceptsJustBelow) {
  // Closed form for the default material: k_max = k_n (3 k_t < k_n), m_min = m_mean / 4 (the
  // smallest disk, radius_min = 0.5; walls.mass = 0.5 is heavier), Gear-5 omega dt = 0.30:
  // dt = 0.30 / sqrt(4 k_n / (m_mean / 4)) = 0.30 / 4 t_s.
  EXPECT_NEAR(Small(64).DtLimit(), 0.075, 1e-12);
  for (double kt : {0.33, 10.0}) {
    biaxial::BiaxialDef d = Small(64);
    d.material.kt_over_kn = kt;
    const double limit = d.DtLimit();
    d.numerics.dt = 0.99 * limit;
    EXPECT_TRUE(d.Validate().empty()) << kt;
    d.numerics.dt = 1.01 * limit;
    ASSERT_EQ(d.Validate().size(), 1u) << kt;
    EXPECT_NE(d.Validate()[0].find("numerics.dt"), std::string::npos);
  }
}

TEST(StudyStability, OverlapGuardFiresOnSoftGrains) {
  biaxial::BiaxialDef d = Small(64);
  d.p0_over_kn = 0.1;
  const std::string e = RunErrorOf(d);
  EXPECT_NE(e.find("overlap"), std::string::npos) << e;
  EXPECT_NE(e.find("between particle"), std::string::npos) << e;
}

TEST(StudyStability, KineticGrowthGuardFiresAboveTheLimitAtLowPressure) {
  // dt = 30 x Validate's limit on a stiff packing (P0 = 1e-6 k_n): the stiffest mode grows
  // exponentially while the overlaps stay far below half a radius (at 15 x and 20 x this
  // packing still runs: its contacts are soft, see docs/numerics.md).
  biaxial::BiaxialDef d = Small(64);
  d.p0_over_kn = 1e-6;
  d.numerics.dt = 30.0 * d.DtLimit();
  const std::string e = RunErrorOf(d);
  EXPECT_NE(e.find("kinetic energy grew without a load increase"), std::string::npos) << e;
  EXPECT_NE(e.find("t_s"), std::string::npos) << e;
}

TEST(StudyStability, NonFiniteGuardFiresWhenTheStateOverflows) {
  // dt = 1e200 t_s (Validate() bypassed): the first steps overflow the wall positions to inf.
  biaxial::BiaxialDef d = Small(64);
  d.numerics.dt = 1e200;
  d.walls.damping_time = 1e210;
  d.stages[0].until.check_every = 1e200;
  d.output.sample_interval = 1e200;
  const std::string e = RunErrorOf(d);
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

TEST(StudyStability, RunawayWallGuardFiresOnATensileConfinement) {
  // A confining "pressure" that pulls (P0 < 0, which Validate() refuses: built here without
  // it): the mobile walls accelerate outwards and leave the sample.
  biaxial::BiaxialDef d = Small(64);
  d.p0_over_kn = -1e-4;
  EXPECT_FALSE(d.Validate().empty());
  const std::string e = RunErrorOf(d);
  EXPECT_NE(e.find("runaway wall"), std::string::npos) << e;
  EXPECT_NE(e.find("t_s"), std::string::npos) << e;
}

// The blow-up dt: bisection (8 runs, geometric) between 0.5 x and 30 x Validate's limit of a
// fixed-time compression (2000 t_s), blow-up = any guard stops the run. Measured
// (docs/numerics.md): two disks 1.06 t_s, 64 disks 1.17 t_s, against the limit 0.075 t_s.
TEST(StudyStability, DtLimitIsConservativeWithinAFactorOf20OnTwoDisksAndAPacking) {
  for (int n : {2, 64}) {
    biaxial::BiaxialDef d = FixedCompression(n, 2000);
    if (n == 2) d.sample.initial_solid_fraction = 0.3;
    const double limit = d.DtLimit();
    const double blow = MeasureBlowUpDt(d, 0.5 * limit, 30 * limit, 8);
    ASSERT_TRUE(std::isfinite(blow)) << n;
    std::printf("N = %d: limit %.4g t_s, blow-up %.4g t_s (%.3g x the limit)\n", n, limit, blow,
                blow / limit);
    EXPECT_GT(blow, limit) << "N = " << n << ": the estimate is not conservative";
    EXPECT_LT(blow, 20 * limit) << "N = " << n << ": the estimate is too pessimistic";
    // The run at the limit itself is sound.
    d.numerics.dt = limit;
    EXPECT_EQ(RunErrorOf(d), "") << n;
  }
}

TEST(StudyStability, DimensionlessResultsDoNotDependOnKn) {
  biaxial::BiaxialDef d = Small(64);
  d.stages[0].until.kinetic_energy_ratio = 0;
  d.stages[0].until.max_time = 4000;
  d.stages[1].dsigma = 0.02;
  const StabilityChecks checks;
  d.material.kn = 1e3;
  const StabilityRun a = RunStabilityDef(d, checks);
  d.material.kn = 1e3 * std::pow(4.0, 15);  // t_s scales by 2^15: exact in floating point
  const StabilityRun b = RunStabilityDef(d, checks);
  d.material.kn = 1e12;
  const StabilityRun c = RunStabilityDef(d, checks);
  for (const StabilityRun* r : {&a, &b, &c}) ASSERT_EQ(r->reason, "");
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_NEAR(b.M_R, a.M_R, kExactScaleTolerance * std::fabs(a.M_R));
  EXPECT_NEAR(b.zeta, a.zeta, kExactScaleTolerance * std::fabs(a.zeta));
  EXPECT_NEAR(c.M_R, a.M_R, kRoundoffScaleTolerance * std::fabs(a.M_R));
  EXPECT_NEAR(c.zeta, a.zeta, kRoundoffZetaTolerance);
}

TEST(StudyStability, EveryCaseEndsAsExpected) {
  // The command: one row per case in the table and in stability.csv, none failed, exit 0.
  const std::string out = std::string(RATCHET_BINARY_DIR) + "/study_test_out";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(RATCHET_BINARY_DIR) + "/ratchet study stability --quick --out " +
                          out + " > " + out + ".log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream csv(out + "/stability.csv");
  ASSERT_TRUE(csv) << out;
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("case,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    const bool ok = line.find(",\"passed\"") != std::string::npos ||
                    line.find(",\"refused: ") != std::string::npos;
    EXPECT_TRUE(ok) << line;
    if (line.rfind("\"P0/kn=1e-1\"", 0) == 0 || line.rfind("\"dt=1.01xlimit\"", 0) == 0) {
      EXPECT_NE(line.find("refused"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(rows, static_cast<int>(StabilityCases(true).size()) + 2);
}

}  // namespace
}  // namespace app
