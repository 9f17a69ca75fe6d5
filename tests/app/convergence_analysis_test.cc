// The reference of a ladder (Richardson where the observed order is clean), the plan of a study
// and the choice of the cheapest setting within a tolerance (app/convergence_analysis.h,
// app/study_convergence.h).
#include "app/convergence_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "app/commands.h"
#include "app/study_convergence.h"
#include "app/study_stability.h"
#include "dem/lab/biaxial_def.h"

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

lab::BiaxialDef Scene() {
  lab::BiaxialDef d = lab::DefaultBiaxial();
  d.name = "plan";
  return d;
}

TEST(ConvergencePlan, LaddersAroundTheSceneShareItsRun) {
  const lab::BiaxialDef scene = Scene();
  const ConvergencePlan plan = PlanConvergence(scene, ConvergenceLadders{});
  // 4 dt rungs x 2 integrators, t0 and N ladders of 4 with the scene as one rung, 4 replicas
  // with the scene as one: 8 + 3 + 3 + 3 distinct runs and the scene itself.
  ASSERT_EQ(plan.cases.size(), 18u);
  EXPECT_EQ(plan.cases[0].id, "base");
  EXPECT_EQ(plan.entries.size(), 8u + 4u + 4u + 4u);
  std::set<std::string> ids;
  for (const ConvergenceCase& c : plan.cases) {
    EXPECT_TRUE(ids.insert(c.id).second) << "repeated id " << c.id;
    EXPECT_TRUE(c.refused.empty()) << c.id << ": " << c.refused;
  }
  int base_uses = 0;
  for (const LadderEntry& e : plan.entries) {
    const lab::BiaxialDef& d = plan.cases[e.case_index].def;
    if (e.case_index == 0) ++base_uses;
    switch (e.knob) {
      case Knob::kDt: {
        lab::BiaxialDef like = scene;
        like.numerics.integrator = e.integrator;
        EXPECT_EQ(d.numerics.integrator, e.integrator);
        EXPECT_DOUBLE_EQ(d.numerics.dt, e.setting * ValidateDtLimit(like));
        EXPECT_DOUBLE_EQ(e.h, d.numerics.dt);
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

TEST(ConvergencePlan, RefusesASceneWithoutCyclesAndBadLadders) {
  lab::BiaxialDef d = Scene();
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
  l.integrators = {lab::IntegratorKind::kGear5};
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
    r.wall_time_s = c.def.sample.particles / c.def.numerics.dt * c.def.stages[1].period * 1e-6;
    r.value[0] = 100.0 * (1.0 + c.def.numerics.dt) * (1.0 + 200.0 / c.def.stages[1].period);
    a.cases.push_back(r);
  }
  a.max_error.assign(plan.entries.size(), kNaN);
  for (std::size_t e = 0; e < plan.entries.size(); ++e) {
    const LadderEntry& en = plan.entries[e];
    const double v = a.cases[en.case_index].value[0];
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
  // The dt errors are dt itself (0.06, 0.03, 0.015, 0.0075), the t0 errors 200 / t0 (0.2, 0.1,
  // 0.05, 0.025).
  Recommendation r = Recommend(plan, a, 0.035);
  ASSERT_TRUE(r.dt.found);
  EXPECT_EQ(plan.cases[plan.entries[r.dt.entry].case_index].id, "dt-gear5-0.4");
  ASSERT_TRUE(r.t0.found);
  EXPECT_EQ(plan.entries[r.t0.entry].setting, 4.0);  // 200/8000 = 2.5 % is the only one
  ASSERT_TRUE(r.n.found);
  EXPECT_EQ(plan.entries[r.n.entry].setting, 0.25);  // cheapest of the equal errors
  EXPECT_TRUE(r.within());
  EXPECT_NEAR(r.estimated_error, r.dt.error + r.t0.error + r.n.error, 1e-15);

  r = Recommend(plan, a, 0.001);
  EXPECT_FALSE(r.dt.found);
  ASSERT_TRUE(r.dt.any);
  EXPECT_EQ(plan.cases[plan.entries[r.dt.entry].case_index].id, "dt-gear5-0.1");  // most accurate
  EXPECT_FALSE(r.within());
}

}  // namespace
}  // namespace app
