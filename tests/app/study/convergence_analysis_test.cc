// The reference of a ladder (Richardson where the observed order is clean), the plan of a study
// and the choice of the cheapest setting within a tolerance (app/study/convergence_analysis.h,
// app/study/convergence.h).
#include "app/study/convergence_analysis.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>

#include "app/io/command_error.h"
#include "app/study/convergence.h"
#include "app/study/stability.h"
#include "dem/biaxial/definition.h"

namespace app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// f(h) = f* + C h^p on h = h0 / r^k, k = 0 .. n-1.
std::vector<Rung> PowerLadder(double f_star, double c, double p, double h0, double r, int n) {
  std::vector<Rung> v;
  for (int k = 0; k < n; ++k) {
    const double h = h0 / std::pow(r, k);
    v.push_back({h, f_star + c * std::pow(h, p), 0.0});
  }
  return v;
}

TEST(Richardson, RecoversTheLimitAndTheOrderOfAPowerLaw) {
  for (double p : {1.0, 2.0, 4.0}) {
    for (double r : {2.0, 3.0}) {
      const Reference ref = EstimateReference(PowerLadder(5.0, 0.7, p, 0.4, r, 4));
      ASSERT_EQ(ref.kind, ReferenceKind::kRichardson) << "p = " << p << ": " << ref.why;
      EXPECT_NEAR(ref.order, p, 1e-9);
      EXPECT_NEAR(ref.value, 5.0, 1e-12);
    }
  }
}

TEST(Richardson, UsesTheThreeFinestRungsInAnyOrder) {
  std::vector<Rung> v = PowerLadder(-2.0, 3.0, 2.0, 1.0, 2.0, 3);
  std::swap(v[0], v[2]);
  const Reference ref = EstimateReference(v);
  ASSERT_EQ(ref.kind, ReferenceKind::kRichardson);
  EXPECT_NEAR(ref.value, -2.0, 1e-12);
}

TEST(Richardson, FallsBackToTheFinestRungWhenTheOrderIsNotClean) {
  // Differences that change sign (noise around the limit).
  std::vector<Rung> v = {{0.4, 1.00, 0.0}, {0.2, 1.02, 0.0}, {0.1, 1.01, 0.0}};
  Reference ref = EstimateReference(v);
  EXPECT_EQ(ref.kind, ReferenceKind::kFinest);
  EXPECT_EQ(ref.value, 1.01);
  EXPECT_NE(ref.why.find("change sign"), std::string::npos) << ref.why;

  // Differences that grow (diverging).
  v = {{0.4, 1.00, 0.0}, {0.2, 1.01, 0.0}, {0.1, 1.05, 0.0}};
  EXPECT_EQ(EstimateReference(v).kind, ReferenceKind::kFinest);

  // Order far too high (a jump between the coarsest rungs only).
  v = PowerLadder(1.0, 1.0, 12.0, 1.0, 2.0, 3);
  ref = EstimateReference(v);
  EXPECT_EQ(ref.kind, ReferenceKind::kFinest);
  EXPECT_NE(ref.why.find("outside"), std::string::npos) << ref.why;

  // Steps not in a constant ratio.
  v = {{0.4, 1.16, 0.0}, {0.2, 1.04, 0.0}, {0.05, 1.0025, 0.0}};
  ref = EstimateReference(v);
  EXPECT_EQ(ref.kind, ReferenceKind::kFinest);
  EXPECT_NE(ref.why.find("ratio"), std::string::npos) << ref.why;

  // A fourth, coarser rung that disagrees with the order of the finest three.
  v = PowerLadder(1.0, 1.0, 2.0, 0.4, 2.0, 4);
  v[0].value += 0.5;
  ref = EstimateReference(v);
  EXPECT_EQ(ref.kind, ReferenceKind::kFinest);
  EXPECT_NE(ref.why.find("another order"), std::string::npos) << ref.why;

  // Too few rungs.
  v.resize(2);
  EXPECT_EQ(EstimateReference(v).kind, ReferenceKind::kFinest);
  EXPECT_EQ(EstimateReference({}).kind, ReferenceKind::kNone);
}

TEST(Richardson, DoesNotExtrapolateNoise) {
  // A clean power law (1.04, 1.01, 1.0025), but the finest difference 0.0075 is within two
  // combined standard errors (2 sqrt(2) 0.003 = 0.0085).
  std::vector<Rung> v = PowerLadder(1.0, 1.0, 2.0, 0.2, 2.0, 3);
  for (Rung& g : v) g.stat_error = 0.003;
  const Reference ref = EstimateReference(v);
  EXPECT_EQ(ref.kind, ReferenceKind::kFinest);
  EXPECT_NE(ref.why.find("noise"), std::string::npos) << ref.why;
  for (Rung& g : v) g.stat_error = 0.0005;
  EXPECT_EQ(EstimateReference(v).kind, ReferenceKind::kRichardson);
}

TEST(Richardson, SkipsRungsWithoutAValue) {
  std::vector<Rung> v = PowerLadder(2.0, 1.0, 1.0, 0.8, 2.0, 4);
  v.push_back({0.01, kNaN, 0.0});  // a failed finest run
  const Reference ref = EstimateReference(v);
  ASSERT_EQ(ref.kind, ReferenceKind::kRichardson);
  EXPECT_NEAR(ref.value, 2.0, 1e-12);
}

TEST(ConvergenceStatistics, RelativeErrorAndSpread) {
  EXPECT_NEAR(RelativeError(1.1, 1.0), 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(RelativeError(-3.0, -2.0), 0.5);
  EXPECT_TRUE(std::isnan(RelativeError(1.0, 0.0)));
  EXPECT_TRUE(std::isnan(RelativeError(kNaN, 1.0)));
  const Spread s = SampleSpread({1.0, 2.0, 3.0, kNaN});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.std_dev, 1.0);
  EXPECT_TRUE(std::isnan(SampleSpread({4.0}).std_dev));
}

biaxial::BiaxialDef Scene() {
  biaxial::BiaxialDef d = biaxial::DefaultBiaxial();
  d.name = "plan";
  return d;
}

TEST(ConvergencePlan, LaddersAroundTheSceneShareItsRun) {
  const biaxial::BiaxialDef scene = Scene();
  const ConvergencePlan plan = PlanConvergence(scene, ConvergenceLadders{});
  // 4 dt rungs x 2 integrators, t0 and N ladders of 4 with the scene as one rung, 8 replicas
  // with the scene as one: 8 + 3 + 3 + 7 distinct runs and the scene itself.
  ASSERT_EQ(plan.cases.size(), 22u);
  EXPECT_EQ(plan.cases[0].id, "base");
  EXPECT_EQ(plan.entries.size(), 8u + 4u + 4u + 8u);
  std::set<std::string> ids;
  for (const ConvergenceCase& c : plan.cases) {
    EXPECT_TRUE(ids.insert(c.id).second) << "repeated id " << c.id;
    EXPECT_TRUE(c.refused.empty()) << c.id << ": " << c.refused;
  }
  int base_uses = 0;
  for (const LadderEntry& e : plan.entries) {
    const biaxial::BiaxialDef& d = plan.cases[e.case_index()].def;
    if (e.case_index() == 0) ++base_uses;
    switch (e.knob) {
      case Knob::kDt: {
        // The rung's integrator and dt are those of the cyclic stage; the compression keeps
        // the scene's integrator and dt, so every rung of both ladders has the same packing.
        EXPECT_EQ(CycleIntegrator(d), e.integrator);
        EXPECT_EQ(d.StageIntegrator(0), scene.numerics.integrator);
        EXPECT_EQ(d.numerics.integrator, scene.numerics.integrator);
        EXPECT_DOUBLE_EQ(d.StageDt(1), e.setting * scene.DtLimit(e.integrator));
        EXPECT_DOUBLE_EQ(e.h, d.StageDt(1));
        EXPECT_EQ(d.StageDt(0), scene.numerics.dt);
        break;
      }
      case Knob::kT0:
        EXPECT_DOUBLE_EQ(d.stages[1].period, e.setting * scene.stages[1].period);
        EXPECT_DOUBLE_EQ(e.h, 1.0 / d.stages[1].period);
        EXPECT_EQ(d.numerics.dt, scene.numerics.dt);
        break;
      case Knob::kN:
        EXPECT_EQ(d.sample.particles,
                  static_cast<int>(std::lround(e.setting * scene.sample.particles)));
        break;
      case Knob::kReplica:
        EXPECT_EQ(static_cast<double>(d.seed), e.setting);
        break;
    }
  }
  EXPECT_EQ(base_uses, 3);  // t0 x1, N x1, replica 0
}

TEST(ConvergencePlan, ARungEqualToTheSceneSharesItsRun) {
  biaxial::BiaxialDef scene = Scene();
  scene.numerics.integrator = dem::IntegratorType::kVelocityVerlet;
  scene.numerics.dt = 0.1 * scene.DtLimit();
  const ConvergencePlan plan = PlanConvergence(scene, ConvergenceLadders{});
  EXPECT_EQ(plan.cases.size(), 21u);
  int shared = 0;
  for (const LadderEntry& e : plan.entries) {
    if (e.knob == Knob::kDt && e.integrator == dem::IntegratorType::kVelocityVerlet && e.setting == 0.1) {
      EXPECT_EQ(e.case_index(), 0u);
      ++shared;
    }
  }
  EXPECT_EQ(shared, 1);
}

TEST(ConvergencePlan, SeedsPerRungRunEveryRungAtEverySeed) {
  ConvergenceLadders l;
  l.seeds_per_rung = 2;
  const ConvergencePlan plan = PlanConvergence(Scene(), l);
  // 8 dt rungs and 3 t0 and 3 N rungs off the scene at 2 seeds, the scene at its 8 seeds.
  EXPECT_EQ(plan.cases.size(), 2u * (8u + 3u + 3u) + 8u);
  for (const LadderEntry& e : plan.entries) {
    if (e.knob == Knob::kReplica) {
      EXPECT_EQ(e.cases.size(), 1u);
      continue;
    }
    ASSERT_EQ(e.cases.size(), 2u);
    const biaxial::BiaxialDef& a = plan.cases[e.cases[0]].def;
    const biaxial::BiaxialDef& b = plan.cases[e.cases[1]].def;
    EXPECT_EQ(b.seed, a.seed + 1);
    EXPECT_EQ(a.numerics.dt, b.numerics.dt);
    EXPECT_EQ(a.stages[1].period, b.stages[1].period);
    EXPECT_EQ(a.sample.particles, b.sample.particles);
    if (e.case_index() == 0) {
      EXPECT_EQ(plan.cases[e.cases[1]].id, "seed-2");  // shared with the replicas
    }
  }
  EXPECT_EQ(plan.cases[plan.entries[0].cases[1]].id, "dt-gear5-0.8-seed2");
}

TEST(ConvergencePlan, RefusesASceneWithoutCyclesAndBadLadders) {
  biaxial::BiaxialDef d = Scene();
  d.stages.resize(1);
  EXPECT_THROW(PlanConvergence(d, ConvergenceLadders{}), CommandError);
  ConvergenceLadders l;
  l.dt_fractions = {0.5, 1.5};
  l.replicas = 1;
  l.results = {"M_R", "mr"};
  const std::vector<std::string> p = LadderProblems(l);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NE(p[0].find("1.5"), std::string::npos);
  EXPECT_NE(p[1].find("replicas"), std::string::npos);
  EXPECT_NE(p[2].find("'mr'"), std::string::npos);
  EXPECT_THROW(PlanConvergence(Scene(), l), CommandError);
}

// A plan with synthetic results: M_R(dt) = 100 (1 + dt), M_R(t0) = 100 (1 + 200 / t0).
TEST(ConvergenceRecommendation, TakesTheCheapestRungWithinTheTolerance) {
  ConvergenceLadders l;
  l.integrators = {dem::IntegratorType::kGear5};
  l.results = {"M_R"};
  const ConvergencePlan plan = PlanConvergence(Scene(), l);
  ConvergenceAnalysis a;
  a.results.push_back({"M_R", true, "", 100.0, 0.0, 0.0});
  for (const ConvergenceCase& c : plan.cases) {
    CaseResult r;
    r.status = "done";
    r.steps = 0;
    r.value.fill(kNaN);
    r.cycle_stderr.fill(0.0);
    r.wall_time_s = c.def.sample.particles / c.def.StageDt(1) * c.def.stages[1].period * 1e-6;
    r.value[0] = 100.0 * (1.0 + c.def.StageDt(1)) * (1.0 + 200.0 / c.def.stages[1].period);
    a.cases.push_back(r);
  }
  a.max_error.assign(plan.entries.size(), kNaN);
  for (std::size_t e = 0; e < plan.entries.size(); ++e) {
    const LadderEntry& en = plan.entries[e];
    EntryResult er;
    er.status = "done";
    er.wall_time_s = er.cost_s = a.cases[en.case_index()].wall_time_s;
    a.entries.push_back(er);
    const double v = a.cases[en.case_index()].value[0];
    if (en.knob == Knob::kDt) {
      const double ref = 100.0 * (1.0 + 200.0 / 2000.0);  // dt -> 0
      a.max_error[e] = RelativeError(v, ref);
    } else if (en.knob == Knob::kT0) {
      const double ref = 100.0 * (1.0 + plan.cases[0].def.numerics.dt);  // t0 -> infinity
      a.max_error[e] = RelativeError(v, ref);
    } else if (en.knob == Knob::kN) {
      a.max_error[e] = en.setting == 2.0 ? kNaN : 0.01;  // the largest N is the reference
    }
  }
  // No statistical error: the bounds are the errors.
  a.max_bound = a.max_error;
  // The dt errors are dt itself (0.06, 0.03, 0.015, 0.0075), the t0 errors 200 / t0 (0.2, 0.1,
  // 0.05, 0.025).
  Recommendation r = Recommend(plan, a, 0.035);
  ASSERT_TRUE(r.dt.found);
  EXPECT_EQ(plan.cases[plan.entries[r.dt.entry].case_index()].id, "dt-gear5-0.4");
  ASSERT_TRUE(r.t0.found);
  EXPECT_EQ(plan.entries[r.t0.entry].setting, 4.0);  // 200/8000 = 2.5 % is the only one
  ASSERT_TRUE(r.n.found);
  EXPECT_EQ(plan.entries[r.n.entry].setting, 0.25);  // cheapest of the equal errors
  EXPECT_TRUE(r.within());
  EXPECT_NEAR(r.estimated_error, r.dt.error + r.t0.error + r.n.error, 1e-15);

  r = Recommend(plan, a, 0.001);
  EXPECT_FALSE(r.dt.found);
  ASSERT_TRUE(r.dt.any);
  EXPECT_EQ(plan.cases[plan.entries[r.dt.entry].case_index()].id, "dt-gear5-0.1");  // most accurate
  EXPECT_FALSE(r.within());
}

// Run directories with a summary.yaml each, written from a model of the results.
std::vector<std::string> WriteSummaries(const ConvergencePlan& plan,
                                        const std::string& name,
                                        const std::function<double(const biaxial::BiaxialDef&)>& m_r) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) /
                        ("ratchet_analysis_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(root);
  std::vector<std::string> dirs;
  for (const ConvergenceCase& c : plan.cases) {
    const fs::path d = root / c.id;
    fs::create_directories(d);
    const double steps = c.def.stages[1].period * c.def.stages[1].cycles / c.def.StageDt(1);
    std::ofstream f(d / "summary.yaml");
    f.precision(17);
    f << "run: {steps: " << steps << ", wall_time_s: " << steps * c.def.sample.particles * 1e-7
      << "}\nresilient:\n  M_R: {value: " << m_r(c.def) << ", stderr: 1e-6}\n"
      << "  zeta: {value: 0.3, stderr: 1e-6}\n"
      << "permanent:\n  strain_rate: {value: 0, stderr: 0}\n  regime: shakedown\n"
      << "hysteresis: {}\n";
    dirs.push_back(d.string());
  }
  return dirs;
}

ConvergenceLadders GearOnly() {
  ConvergenceLadders l;
  l.integrators = {dem::IntegratorType::kGear5};
  l.t0_factors = {1.0, 2.0, 4.0};
  l.n_factors = {1.0, 2.0};
  l.replicas = 3;
  return l;
}

// M_R = 100 (1 + 50 dt^2) (1 + 100 / t0) (1 + 1e-4 (seed - 1)): second order in dt, first order
// in 1/t0, a 1e-4 spread over seeds (well below the differences between rungs); zeta constant;
// the strain rate 0 (shakedown).
TEST(ConvergenceAnalysis, ExtrapolatesCleanLaddersThroughTheRunSummaries) {
  const ConvergencePlan plan = PlanConvergence(Scene(), GearOnly());
  const auto m_r = [](const biaxial::BiaxialDef& d) {
    return 100.0 * (1.0 + 50.0 * d.StageDt(1) * d.StageDt(1)) * (1.0 + 100.0 / d.stages[1].period) *
           (1.0 + 1e-4 * (static_cast<double>(d.seed) - 1));
  };
  const std::vector<std::string> dirs = WriteSummaries(plan, "clean", m_r);
  const ConvergenceAnalysis a =
      AnalyseConvergence(plan, dirs, std::vector<std::string>(plan.cases.size(), "done"));
  ASSERT_EQ(a.rows.size(), plan.entries.size() * kNumResults);
  EXPECT_TRUE(a.results[0].counted);   // M_R
  EXPECT_TRUE(a.results[1].counted);   // zeta
  EXPECT_FALSE(a.results[5].counted);  // strain_rate: 0, shakedown
  EXPECT_NEAR(a.results[0].rel_replica_error, 1e-4 / (1.0 + 1e-4), 1e-12);
  EXPECT_NEAR(a.results[0].rel_cycle_error, 1e-6 / a.results[0].base_value, 1e-15);
  for (const ConvergenceRow& row : a.rows) {
    const LadderEntry& e = plan.entries[row.entry];
    if (row.result != 0 || e.knob == Knob::kReplica || e.knob == Knob::kN) continue;
    ASSERT_EQ(row.reference.kind, ReferenceKind::kRichardson) << row.reference.why;
    const biaxial::BiaxialDef& d = plan.cases[e.case_index()].def;
    if (e.knob == Knob::kDt) {
      EXPECT_NEAR(row.reference.order, 2.0, 1e-6);
      EXPECT_NEAR(row.reference.value, 105.0, 1e-8);  // dt -> 0 at t0 = 2000
      EXPECT_NEAR(row.rel_error, 50.0 * d.StageDt(1) * d.StageDt(1), 1e-9);
      // The bound adds two statistical errors of the rung and of the extrapolated reference:
      // the cycle-to-cycle ones (the dt rungs share the packing).
      const double sigma = a.entries[row.entry].stat_error[0];
      EXPECT_EQ(sigma, 1e-6);
      EXPECT_NEAR(row.rel_error_bound - row.rel_error,
                  2.0 * std::hypot(sigma, row.reference.stat_error) / row.reference.value,
                  1e-12);
      EXPECT_GT(row.reference.stat_error, sigma);  // extrapolation amplifies the noise
    } else {
      EXPECT_NEAR(row.reference.order, 1.0, 1e-6);
      EXPECT_NEAR(row.reference.value, 100.0 * (1.0 + 50.0 * 0.05 * 0.05), 1e-8);
      EXPECT_NEAR(row.rel_error, 100.0 / d.stages[1].period, 1e-9);
    }
  }
  // Every run's wall time is 1e-7 s a particle-step: the cost is the wall time.
  for (const EntryResult& er : a.entries) {
    if (er.status == "done") {
      EXPECT_NEAR(er.cost_s, er.wall_time_s, 1e-12 * er.wall_time_s);
    }
  }
  // The cheapest within 4.9 %: dt = 0.4 of the limit (0.03 t_s: 4.5 %), t0 x 2 (2.5 %; x 1 is
  // 5 %), and N x 1 (the results do not depend on N: 0 against N x 2, the reference).
  const Recommendation r = Recommend(plan, a, 0.049);
  ASSERT_TRUE(r.dt.found && r.t0.found && r.n.found);
  EXPECT_EQ(plan.entries[r.dt.entry].setting, 0.4);
  EXPECT_EQ(plan.entries[r.t0.entry].setting, 2.0);
  EXPECT_EQ(plan.entries[r.n.entry].setting, 1.0);
  EXPECT_EQ(r.n.error, 0.0);
  EXPECT_NEAR(r.estimated_error, 50.0 * 0.03 * 0.03 + 100.0 / 4000.0, 1e-9);
  EXPECT_GT(r.error_bound, r.estimated_error);
  EXPECT_LT(r.error_bound, r.estimated_error + 2e-3);  // three bounds of 2e-4 .. 5e-4 each
  std::filesystem::remove_all(std::filesystem::path(dirs[0]).parent_path());
}

TEST(ConvergenceAnalysis, NothingMeasuredMeansNoSettingIsWithinAnyTolerance) {
  ConvergenceLadders only_m_r = GearOnly();
  only_m_r.results = {"M_R"};
  const ConvergencePlan plan = PlanConvergence(Scene(), only_m_r);
  const std::vector<std::string> dirs =
      WriteSummaries(plan, "nothing", [](const biaxial::BiaxialDef&) { return std::nan(""); });
  const ConvergenceAnalysis a =
      AnalyseConvergence(plan, dirs, std::vector<std::string>(plan.cases.size(), "done"));
  for (double e : a.max_error) EXPECT_TRUE(std::isnan(e));
  const Recommendation r = Recommend(plan, a, 1e9);
  EXPECT_FALSE(r.dt.found);
  EXPECT_FALSE(r.dt.any);
  EXPECT_FALSE(r.within());
  std::filesystem::remove_all(std::filesystem::path(dirs[0]).parent_path());
}

}  // namespace
}  // namespace app
