// The virtual biaxial test on small samples: stress control, equilibrium criteria, the energy
// balance per cycle, determinism and bit-identical restore.
#include "dem/biaxial/driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>

namespace biaxial {
namespace {

BiaxialDef SmallScene(int particles, double dsigma, double period, int cycles) {
  BiaxialDef d = DefaultBiaxial();
  d.sample.particles = particles;
  d.stages[1].dsigma = dsigma;
  d.stages[1].period = period;
  d.stages[1].cycles = cycles;
  d.output.samples_per_cycle = 40;
  return d;
}

// Records samples and stops after the n-th checkpoint when asked.
class Recorder : public BiaxialObserver {
 public:
  explicit Recorder(int stop_after = 0) : stop_after_(stop_after) {}
  void OnSample(const SampleRow& r) override { rows.push_back(r); }
  void OnCheckpoint(const BiaxialTest&) override {
    if (stop_after_ > 0 && ++checkpoints_ >= stop_after_) stop_ = true;
  }
  bool KeepGoing() override { return !stop_; }
  std::vector<SampleRow> rows;

 private:
  int stop_after_;
  int checkpoints_ = 0;
  bool stop_ = false;
};

TEST(BiaxialTest, CompressionEndsWhenTheEquilibriumCriteriaHold) {
  BiaxialDef d = SmallScene(64, 0.1, 500, 1);
  d.stages.resize(1);
  BiaxialTest test(d);
  ASSERT_TRUE(test.Run(nullptr));
  ASSERT_EQ(test.stage_ends().size(), 1u);
  EXPECT_EQ(test.stage_ends()[0].ended.rfind("equilibrium", 0), 0u) << test.stage_ends()[0].ended;
  // Both wall stresses are at P0 within the criterion, and the sample is dense.
  const SampleRow m = test.Measure();
  EXPECT_NEAR(m.sigma1, 1.0, 2 * d.stages[0].until.wall_stress_error);
  EXPECT_NEAR(m.sigma2, 1.0, 2 * d.stages[0].until.wall_stress_error);
  EXPECT_GT(m.solid_fraction, 0.75);
  // A mechanically stable frictional packing is at least isostatic: the grains that carry load
  // (two or more contacts, walls included; rattlers excluded) have on average Z >= d + 1 = 3.
  std::vector<int> z(test.world().num_particles(), 0);
  test.world().ForEachContact([&](const dem::ContactInfo& c) {
    ++z[c.i];
    if (!c.with_wall) ++z[c.j];
  });
  double sum = 0;
  int carrying = 0;
  for (int k : z) {
    if (k < 2) continue;
    sum += k;
    ++carrying;
  }
  ASSERT_GT(carrying, 0);
  EXPECT_GE(sum / carrying, 3.0);
}

// A compression-only scene of 64 disks at the default pressure, prepared as `prep` says.
std::unique_ptr<BiaxialTest> Prepared(const PreparationDef& prep) {
  BiaxialDef d = SmallScene(64, 0.1, 500, 1);
  d.stages.resize(1);
  d.stages[0].preparation = prep;
  EXPECT_TRUE(d.Validate().empty());
  auto test = std::make_unique<BiaxialTest>(d);
  EXPECT_TRUE(test->Run(nullptr));
  return test;
}

TEST(BiaxialTest, APreparationFrictionChangesThePackingAndThenTheTestFrictionHolds) {
  PreparationDef low, high;
  low.friction = 0.01;
  high.friction = 1.0;
  const auto pa = Prepared(low), pb = Prepared(high);
  const BiaxialTest &a = *pa, &b = *pb;
  const StageEnd& ea = a.stage_ends().back();
  const StageEnd& eb = b.stage_ends().back();
  // The preparation changes the packing the test starts from. (Friction resists the
  // rearrangements that densify a packing, but the compression at the test friction that follows
  // lets a loose packing collapse, so the sign is not fixed for a sample this small.)
  EXPECT_GT(std::fabs(ea.solid_fraction - eb.solid_fraction), 0.005);
  EXPECT_EQ(ea.preparation_friction, 0.01);
  EXPECT_EQ(ea.preparation_trials, 0);
  // The test starts at the material's friction and at rest under it (the second phase).
  EXPECT_EQ(a.world().def().contact.friction_coefficient, 0.1);
  EXPECT_EQ(b.world().def().contact.friction_coefficient, 0.1);
  EXPECT_NE(eb.ended.find("then at friction 0.1: equilibrium"), std::string::npos) << eb.ended;
}

TEST(BiaxialTest, ASolidFractionTargetIsMetAndIsTheRunOfTheFrictionFound) {
  PreparationDef low, high;
  low.friction = 0.01;
  high.friction = 1.0;
  const double phi_a = Prepared(high)->stage_ends().back().solid_fraction;
  const double phi_b = Prepared(low)->stage_ends().back().solid_fraction;
  // A target between the ends, with a band that leaves both ends outside it.
  PreparationDef target;
  target.solid_fraction = 0.5 * (phi_a + phi_b);
  target.tolerance = 0.4 * std::fabs(phi_a - phi_b);
  target.friction_min = 0.01;
  target.friction_max = 1.0;
  const auto pt = Prepared(target);
  const BiaxialTest& t = *pt;
  const StageEnd& e = t.stage_ends().back();
  EXPECT_NEAR(e.solid_fraction, target.solid_fraction, target.tolerance) << e.ended;
  EXPECT_GE(e.preparation_trials, 3);  // both ends (outside the band) and a bisection
  EXPECT_GT(e.preparation_friction, 0.01);
  EXPECT_LT(e.preparation_friction, 1.0);
  // The stage is the run `friction: mu_p` gives, bit for bit.
  PreparationDef given;
  given.friction = e.preparation_friction;
  const auto g = Prepared(given);
  EXPECT_EQ(g->StateHash(), t.StateHash());
  EXPECT_EQ(g->stage_ends().back().solid_fraction, e.solid_fraction);
}

TEST(BiaxialTest, AnUnreachableSolidFractionEndsWithAWarning) {
  PreparationDef target;
  target.solid_fraction = 0.99;  // above any random packing of disks
  const auto t = Prepared(target);
  const StageEnd& e = t->stage_ends().back();
  EXPECT_NE(e.ended.find("warning: not within tolerance"), std::string::npos) << e.ended;
  EXPECT_EQ(e.preparation_trials, 2);  // both ends are below the target: no bisection
  EXPECT_TRUE(e.preparation_friction == target.friction_min ||
              e.preparation_friction == target.friction_max);
}

TEST(BiaxialTest, PreparationIsValidated) {
  BiaxialDef d = SmallScene(64, 0.1, 500, 2);
  d.stages[0].preparation.friction = 0.2;
  d.stages[0].preparation.solid_fraction = 0.8;
  d.stages[1].preparation.friction = 0.3;
  std::string all;
  for (const std::string& p : d.Validate()) all += p + "\n";
  EXPECT_NE(all.find("loading.stages[0].preparation: give either"), std::string::npos) << all;
  EXPECT_NE(all.find("loading.stages[1].preparation: only a compression"), std::string::npos) << all;
  d = SmallScene(64, 0.1, 500, 2);
  d.material.friction = 0;
  d.stages[0].preparation.friction = 0.2;
  all.clear();
  for (const std::string& p : d.Validate()) all += p + "\n";
  EXPECT_NE(all.find("needs a frictional material"), std::string::npos) << all;
}

TEST(BiaxialTest, CompressionGivesUpAtMaxTimeWithAWarning) {
  BiaxialDef d = SmallScene(64, 0.1, 500, 1);
  d.stages.resize(1);
  d.stages[0].until.max_time = 100;  // far too short to reach equilibrium from a loose sample
  BiaxialTest test(d);
  ASSERT_TRUE(test.Run(nullptr));
  EXPECT_NE(test.stage_ends()[0].ended.find("max_time reached"), std::string::npos);
  EXPECT_NEAR(test.time(), 100.0, d.stages[0].until.check_every + 1e-9);
}

TEST(BiaxialTest, StressControlFollowsEq11AndHoldsSigma1) {
  const double dsigma = 0.15;
  BiaxialTest test(SmallScene(100, dsigma, 2000, 3));
  Recorder rec;
  ASSERT_TRUE(test.Run(&rec));
  ASSERT_EQ(test.cycles().size(), 3u);
  for (const CycleRecord& c : test.cycles()) {
    // sigma_1 = P0 through every cycle: RMS within 1 %, worst sample within 5 %.
    EXPECT_LT(c.sigma1_rms_error, 0.01) << "cycle " << c.cycle;
    EXPECT_LT(c.sigma1_error, 0.05) << "cycle " << c.cycle;
  }
  // sigma_2 follows Eq. 11: compare every cyclic sample with the target at its time.
  const double t_start = test.stage_ends()[0].t_end;
  double worst = 0;
  for (const SampleRow& r : rec.rows) {
    if (r.cycle == 0) continue;
    const double phase = (r.t - t_start) / 2000.0;
    const double target = 1.0 + 0.5 * dsigma * (1.0 - std::cos(2.0 * M_PI * phase));
    worst = std::max(worst, std::fabs(r.sigma2 - target));
  }
  EXPECT_LT(worst, 0.2 * dsigma);
}

TEST(BiaxialTest, EnergyBalanceClosesInEveryCycle) {
  BiaxialTest test(SmallScene(64, 0.2, 500, 3));
  ASSERT_TRUE(test.Run(nullptr));
  for (const CycleRecord& c : test.cycles()) {
    // boundary work = change of stored energy + friction + viscous dissipation, to 1 %.
    EXPECT_LT(std::fabs(c.energy_balance_error), 0.01) << "cycle " << c.cycle;
    EXPECT_GT(c.dissipated_friction, 0.0);
    EXPECT_GT(c.dissipated_viscous, 0.0);
    EXPECT_GT(c.A_H_loop, 0.0);  // the loop is run anticlockwise in (gamma, q): work is dissipated
  }
}

TEST(BiaxialTest, SameSceneSameNumbersAndRestoreContinuesBitForBit) {
  const BiaxialDef d = SmallScene(64, 0.2, 400, 4);
  BiaxialDef d2 = d;
  d2.output.checkpoint_every_cycles = 1;

  BiaxialTest straight(d2);
  ASSERT_TRUE(straight.Run(nullptr));

  // Stop a few steps after the third checkpoint (compression end, cycles 1 and 2): Save and
  // Restore from the middle of a cycle, where the cycle accumulators must carry over too.
  BiaxialTest again(d2);
  Recorder to_cycle2(/*stop_after=*/3);
  ASSERT_FALSE(again.Run(&to_cycle2));
  std::stringstream blob(std::ios::in | std::ios::out | std::ios::binary);
  again.Save(blob);
  BiaxialTest resumed(d2);
  resumed.Restore(blob);
  EXPECT_EQ(resumed.StateHash(), again.StateHash());
  ASSERT_TRUE(resumed.Run(nullptr));

  EXPECT_EQ(resumed.StateHash(), straight.StateHash());
  ASSERT_EQ(resumed.cycles().size(), straight.cycles().size());
  for (std::size_t k = 0; k < straight.cycles().size(); ++k) {
    EXPECT_EQ(resumed.cycles()[k].gamma_p, straight.cycles()[k].gamma_p);
    EXPECT_EQ(resumed.cycles()[k].M_R, straight.cycles()[k].M_R);
    EXPECT_EQ(resumed.cycles()[k].A_H_loop, straight.cycles()[k].A_H_loop);
    EXPECT_EQ(resumed.cycles()[k].energy_balance_error, straight.cycles()[k].energy_balance_error);
  }
  // A different seed is a different sample, hence a different state.
  BiaxialDef d3 = d2;
  d3.seed = 2;
  BiaxialTest other(d3);
  ASSERT_TRUE(other.Run(nullptr));
  EXPECT_NE(other.StateHash(), straight.StateHash());
}

// Two runs whose stage 0 (the compression) must be the same run, sample for sample.
void ExpectTheSameCompression(const Recorder& a, const Recorder& b) {
  std::vector<SampleRow> ac, bc;
  for (const SampleRow& r : a.rows) if (r.stage == 0) ac.push_back(r);
  for (const SampleRow& r : b.rows) if (r.stage == 0) bc.push_back(r);
  ASSERT_EQ(ac.size(), bc.size());
  for (std::size_t k = 0; k < ac.size(); ++k) {
    EXPECT_EQ(ac[k].t, bc[k].t);
    EXPECT_EQ(ac[k].eps1, bc[k].eps1);
    EXPECT_EQ(ac[k].kinetic_energy, bc[k].kinetic_energy);
  }
}

// A checkpoint saved where `ratchet simulate` saves it, in OnCheckpoint at the compression's
// end (the stage boundary, where a stage's own dt or integrator takes over), and one saved
// after stopping inside cycles 1 and 2, each restored into a fresh test: the run `straight`
// of `def`, bit for bit.
void ExpectCheckpointsResumeTheRun(const BiaxialDef& def, const BiaxialTest& straight) {
  struct SaveAtFirstCheckpoint : BiaxialObserver {
    std::stringstream blob{std::ios::in | std::ios::out | std::ios::binary};
    bool saved = false;
    void OnCheckpoint(const BiaxialTest& t) override {
      if (!saved) t.Save(blob);
      saved = true;
    }
  } at_boundary;
  BiaxialTest boundary(def);
  ASSERT_TRUE(boundary.Run(&at_boundary));
  BiaxialTest from_boundary(def);
  from_boundary.Restore(at_boundary.blob);
  ASSERT_TRUE(from_boundary.Run(nullptr));
  EXPECT_EQ(from_boundary.StateHash(), straight.StateHash());
  for (int stop_after : {1, 2}) {
    BiaxialTest again(def);
    Recorder stop(stop_after);
    ASSERT_FALSE(again.Run(&stop));
    std::stringstream blob(std::ios::in | std::ios::out | std::ios::binary);
    again.Save(blob);
    BiaxialTest resumed(def);
    resumed.Restore(blob);
    ASSERT_TRUE(resumed.Run(nullptr));
    EXPECT_EQ(resumed.StateHash(), straight.StateHash()) << "stopped after checkpoint " << stop_after;
    EXPECT_EQ(resumed.cycles().back().M_R, straight.cycles().back().M_R);
  }
}

// A stage with its own dt: the compression is the same run as without it, bit for bit; the
// cycles take period / dt steps each; Save and Restore in the middle of such a stage continue
// bit for bit (the world's dt is the stage's at both ends).
TEST(BiaxialTest, AStageWithItsOwnTimeStepCyclesTheSameCompressedPacking) {
  const BiaxialDef plain = SmallScene(64, 0.2, 400, 3);
  BiaxialDef fine = plain;
  fine.stages[1].dt = 0.02;  // [t_s], against numerics.dt = 0.05
  fine.output.checkpoint_every_cycles = 1;
  ASSERT_TRUE(fine.Validate().empty());
  Recorder a, b;
  BiaxialTest p(plain), f(fine);
  ASSERT_TRUE(p.Run(&a));
  ASSERT_TRUE(f.Run(&b));
  ExpectTheSameCompression(a, b);
  const double t_compressed = p.stage_ends()[0].t_end;
  EXPECT_EQ(f.stage_ends()[0].t_end, t_compressed);
  const std::int64_t compression_steps = std::llround(t_compressed / 0.05);
  EXPECT_EQ(p.steps_done(), compression_steps + 3 * 400 / 0.05);
  EXPECT_EQ(f.steps_done(), compression_steps + std::llround(3 * 400 / 0.02));
  EXPECT_NEAR(f.stage_ends()[1].t_end - f.stage_ends()[1].t_start, 3 * 400.0, 1e-6);
  EXPECT_EQ(f.stage_ends()[1].t_start, t_compressed);
  ASSERT_EQ(f.cycles().size(), 3u);
  EXPECT_DOUBLE_EQ(f.cycles()[0].t_end, 400.0);
  // The cycles see the same packing at another dt: close results, not the same bits.
  EXPECT_NE(f.cycles()[2].M_R, p.cycles()[2].M_R);
  EXPECT_NEAR(f.cycles()[2].M_R, p.cycles()[2].M_R, 0.2 * std::abs(p.cycles()[2].M_R));

  // Saved at the stage boundary, where the dt changes, or inside the cycles: the same run.
  ExpectCheckpointsResumeTheRun(fine, f);
}

TEST(BiaxialTest, AStageTimeStepAboveTheLimitIsRefused) {
  BiaxialDef d = SmallScene(64, 0.2, 400, 3);
  d.stages[1].dt = 0.08;  // the Gear-5 limit of the default material is 0.075 t_s
  std::vector<std::string> p = d.Validate();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("loading.stages[1].dt: must be below the gear5 stability limit", 0), 0u)
      << p[0];
  d.stages[1].dt = -1;
  p = d.Validate();
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p[0].rfind("loading.stages[1].dt: must be >= 0", 0), 0u) << p[0];
}

// A stage with its own integrator: a Gear-5 compression cycled by velocity Verlet. The
// compression is the plain run's bit for bit; the cycles run the same packing with the other
// scheme (close, not the same bits); a checkpoint at the switch or inside the Verlet cycles
// continues bit for bit; and the same scene cycled by Verlet from a Verlet compression is
// another packing.
TEST(BiaxialTest, AStageWithItsOwnIntegratorCyclesTheSameCompressedPacking) {
  const BiaxialDef plain = SmallScene(64, 0.2, 400, 3);
  BiaxialDef switched = plain;
  switched.stages[1].integrator = dem::IntegratorType::kVelocityVerlet;
  switched.stages[1].dt = 0.2;  // [t_s]: 0.4 of Verlet's limit, above Gear's
  switched.output.checkpoint_every_cycles = 1;
  ASSERT_TRUE(switched.Validate().empty()) << switched.Validate()[0];
  Recorder a, b;
  BiaxialTest p(plain), s(switched);
  ASSERT_TRUE(p.Run(&a));
  ASSERT_TRUE(s.Run(&b));
  ExpectTheSameCompression(a, b);
  const double t_compressed = p.stage_ends()[0].t_end;
  EXPECT_EQ(s.stage_ends()[0].t_end, t_compressed);
  EXPECT_EQ(s.steps_done(), std::llround(t_compressed / 0.05) + std::llround(3 * 400 / 0.2));
  ASSERT_EQ(s.cycles().size(), 3u);
  EXPECT_NE(s.cycles()[2].M_R, p.cycles()[2].M_R);
  EXPECT_NEAR(s.cycles()[2].M_R, p.cycles()[2].M_R, 0.2 * std::abs(p.cycles()[2].M_R));
  EXPECT_NEAR(s.cycles()[2].gamma_p, p.cycles()[2].gamma_p, 0.5 * std::abs(p.cycles()[2].gamma_p) + 1e-6);

  // Saved at the switch or inside the Verlet cycles: the same run.
  ExpectCheckpointsResumeTheRun(switched, s);
  // Verlet throughout: it compresses another packing.
  BiaxialDef verlet = switched;
  verlet.numerics.integrator = dem::IntegratorType::kVelocityVerlet;
  verlet.stages[1].integrator.reset();
  BiaxialTest v(verlet);
  ASSERT_TRUE(v.Run(nullptr));
  EXPECT_NE(v.stage_ends()[0].t_end, t_compressed);
}

TEST(BiaxialTest, AStageIntegratorIsHeldToItsOwnTimeStepLimit) {
  BiaxialDef d = SmallScene(64, 0.2, 400, 3);
  d.numerics.integrator = dem::IntegratorType::kVelocityVerlet;
  d.numerics.dt = 0.2;  // [t_s]: within Verlet's limit (0.5), above Gear's (0.075)
  ASSERT_TRUE(d.Validate().empty());
  d.stages[1].integrator = dem::IntegratorType::kGear5;  // at numerics.dt
  std::vector<std::string> p = d.Validate();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("loading.stages[1].integrator: gear5 runs at numerics.dt = 0.2 t_s, which "
                       "must be below the gear5 stability limit", 0), 0u) << p[0];
  EXPECT_NE(p[0].find("(give the stage its own dt)"), std::string::npos) << p[0];
  d.stages[1].dt = 0.05;
  EXPECT_TRUE(d.Validate().empty());
  d.stages[1].dt = 0.08;
  p = d.Validate();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("loading.stages[1].dt: must be below the gear5 stability limit", 0), 0u) << p[0];
}

TEST(BiaxialTest, ExcessiveOverlapStopsTheRunWithADiagnostic) {
  // At P0 = 0.1 k_n the area law needs overlaps near half a radius in the strong force chains:
  // far outside the law's range; the run must stop, naming the contact, the time and the value.
  BiaxialDef d = SmallScene(64, 0.1, 500, 1);
  d.p0_over_kn = 0.1;
  d.stages.resize(1);
  BiaxialTest test(d);
  try {
    test.Run(nullptr);
    FAIL() << "the run should have stopped";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("overlap"), std::string::npos) << what;
    EXPECT_NE(what.find("between particle"), std::string::npos) << what;
    EXPECT_NE(what.find("t_s"), std::string::npos) << what;
  }
}

// The Fig. 7 material (data/scenes/paper/fig7.yaml) on 64 disks at P0 = 1e-2 k_n, prepared at
// mu_p = 0.45: under the full P0 from the first step the walls cross the loose start's gap and
// hit the packing (an overlap beyond 0.5 R at t = 60 t_s); with the pressure ramped over 500 t_s
// the same compression comes to rest.
BiaxialDef HighPressureCompression(double ramp_time) {
  BiaxialDef d = SmallScene(64, 0.1, 500, 1);
  d.material.kn = 1.6e6;
  d.material.normal_damping_time = 4000;
  d.material.tangential_damping_time = 8;
  d.material.wall_damping_time = 4000;
  d.p0_over_kn = 1e-2;
  d.stages.resize(1);
  d.stages[0].preparation.friction = 0.45;
  d.stages[0].ramp_time = ramp_time;
  return d;
}

TEST(BiaxialTest, APressureRampKeepsAHighPressureCompressionWithinTheOverlapGuard) {
  for (double t : {0.0, 500.0}) EXPECT_TRUE(HighPressureCompression(t).Validate().empty());
  BiaxialTest at_once(HighPressureCompression(0));
  EXPECT_THROW(at_once.Run(nullptr), RunError);

  const double ramp = 500;
  BiaxialTest ramped(HighPressureCompression(ramp));
  Recorder rec;
  ASSERT_TRUE(ramped.Run(&rec));
  const StageEnd& e = ramped.stage_ends().back();
  EXPECT_NE(e.ended.find("then at friction 0.1: equilibrium"), std::string::npos) << e.ended;
  // Equilibrium is not checked before the ramp is over. The grains' stress on the walls
  // oscillates about the target (the lightly damped walls), but over T/4 ... T/2 it follows the
  // ramp's target t / T (mean 0.375 P0), not P0.
  EXPECT_GE(e.t_end, ramp);
  double sum = 0;
  int n = 0;
  for (const SampleRow& r : rec.rows) {
    if (r.t < ramp / 4 || r.t >= ramp / 2) continue;
    sum += 0.5 * (r.sigma1 + r.sigma2);
    ++n;
  }
  ASSERT_GT(n, 5);
  EXPECT_LT(sum / n, 0.6);
  const SampleRow m = ramped.Measure();
  EXPECT_NEAR(m.sigma1, 1.0, 2 * ramped.def().stages[0].until.wall_stress_error);
}

TEST(BiaxialTest, APressureRampOutsideACompressionOrBeyondMaxTimeIsRefused) {
  BiaxialDef d = HighPressureCompression(2e6);  // until.max_time = 1e6
  BiaxialDef c = SmallScene(64, 0.1, 500, 1);
  c.stages[1].ramp_time = 100;
  for (const BiaxialDef& bad : {d, c}) {
    const auto problems = bad.Validate();
    ASSERT_FALSE(problems.empty());
    EXPECT_NE(problems.front().find("ramp_time"), std::string::npos) << problems.front();
  }
}

TEST(BiaxialTest, KineticEnergyGrowthUnderAConstantLoadStopsTheRun) {
  // dt = 2.25 t_s, 30 x Validate()'s limit, on a stiff packing (P0 = 1e-6 k_n): the stiffest
  // mode grows exponentially while the overlaps stay far below half a radius, so neither the
  // NaN nor the overlap guard fires first; the energy balance bound does, during compression.
  BiaxialDef d = SmallScene(64, 0.1, 500, 1);
  d.p0_over_kn = 1e-6;
  d.numerics.dt = 2.25;
  d.stages.resize(1);
  BiaxialTest test(d);
  try {
    test.Run(nullptr);
    FAIL() << "the run should have stopped";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("kinetic energy grew without a load increase"), std::string::npos)
        << what;
    EXPECT_NE(what.find("E_kin"), std::string::npos) << what;
    EXPECT_NE(what.find("t_s"), std::string::npos) << what;
  }
  // The same scene at the default dt runs through its compression without the guard firing.
  d.numerics.dt = 0.05;
  d.stages[0].until.max_time = 5000;
  BiaxialTest sound(d);
  EXPECT_TRUE(sound.Run(nullptr));
}

TEST(BiaxialTest, RestoreRefusesAForeignCheckpoint) {
  BiaxialTest test(SmallScene(64, 0.2, 400, 1));
  std::stringstream junk("not a checkpoint");
  EXPECT_THROW(test.Restore(junk), std::runtime_error);
}

}  // namespace
}  // namespace biaxial
