#include "dem/lab/cycle_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lab {
namespace {

TEST(FillResilient, Eqs13To15) {
  CycleRecord r;
  // Peak: eps1 = -1e-4 (lateral extension), eps2 = 3e-4; end: eps1 = -0.2e-4, eps2 = 0.5e-4.
  FillResilient(-1e-4, 3e-4, -0.2e-4, 0.5e-4, 0.14, &r);
  EXPECT_DOUBLE_EQ(r.eps2_R, 2.5e-4);
  EXPECT_DOUBLE_EQ(r.eps1_R, -0.8e-4);
  EXPECT_DOUBLE_EQ(r.gamma_R, 3.3e-4);
  EXPECT_DOUBLE_EQ(r.M_R, 0.14 / 3.3e-4);
  EXPECT_DOUBLE_EQ(r.zeta, 0.8 / 2.5);
}

TEST(LinearSlope, MatchesClosedFormAndZeroResidualGivesZeroError) {
  const Estimate e = LinearSlope({1, 2, 3, 4}, {2, 4, 6, 8});
  EXPECT_DOUBLE_EQ(e.value, 2.0);
  EXPECT_NEAR(e.stderr_, 0.0, 1e-15);
  // y = (2, 1, 4, 3): sxy = 3, sxx = 5, slope 0.6; residuals (0.4, -1.2, 1.2, -0.4), ss = 3.2.
  const Estimate f = LinearSlope({1, 2, 3, 4}, {2, 1, 4, 3});
  EXPECT_NEAR(f.value, 0.6, 1e-14);
  EXPECT_NEAR(f.stderr_, std::sqrt(3.2 / 2 / 5), 1e-14);
}

std::vector<CycleRecord> Cycles(int n, double rate, double transient, double noise, int seed) {
  std::mt19937 gen(static_cast<unsigned>(seed));
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<CycleRecord> out;
  for (int N = 1; N <= n; ++N) {
    CycleRecord c;
    c.cycle = N;
    // Post-compaction: an extra accumulation decaying over ~5 cycles, then a constant rate.
    c.gamma_p = rate * N + transient * (1 - std::exp(-N / 5.0)) + noise * g(gen);
    c.M_R = 300 + g(gen);
    c.zeta = 0.3;
    c.A_H_loop = 1e-5;
    out.push_back(c);
  }
  return out;
}

TEST(AnalyseSteadyState, FindsTheTransientAndTheRate) {
  const auto cycles = Cycles(80, 1e-5, 2e-3, 1e-7, 1);
  const SteadyState s = AnalyseSteadyState(cycles, AnalysisDef{});
  ASSERT_TRUE(s.found);
  EXPECT_GT(s.first_cycle, 10);  // the transient (2e-3 over ~5 cycles) is excluded
  EXPECT_LT(s.first_cycle, 45);
  EXPECT_EQ(s.last_cycle, 80);
  EXPECT_NEAR(s.strain_rate.value, 1e-5, 3 * s.strain_rate.stderr_ + 1e-8);
  EXPECT_EQ(s.regime, Regime::kRatcheting);
  EXPECT_NEAR(s.M_R.value, 300, 4 * s.M_R.stderr_);
}

TEST(AnalyseSteadyState, NoNetAccumulationIsShakedown) {
  const auto cycles = Cycles(60, 0.0, 1e-3, 1e-7, 2);
  EXPECT_EQ(AnalyseSteadyState(cycles, AnalysisDef{}).regime, Regime::kShakedown);
}

TEST(AnalyseSteadyState, DecreasingStrainClaimsNoRegime) {
  const auto cycles = Cycles(60, -1e-5, 0.0, 1e-7, 4);
  const SteadyState s = AnalyseSteadyState(cycles, AnalysisDef{});
  EXPECT_EQ(s.regime, Regime::kUndetermined);
  EXPECT_NE(s.note.find("decreases"), std::string::npos);
}

TEST(AnalyseSteadyState, GrowingRateIsCollapse) {
  std::vector<CycleRecord> cycles;
  for (int N = 1; N <= 60; ++N) {
    CycleRecord c;
    c.cycle = N;
    c.gamma_p = 1e-4 * std::exp(N / 10.0);
    cycles.push_back(c);
  }
  EXPECT_EQ(AnalyseSteadyState(cycles, AnalysisDef{}).regime, Regime::kCollapse);
}

TEST(AnalyseSteadyState, TooFewCyclesIsReported) {
  const SteadyState s = AnalyseSteadyState(Cycles(3, 1e-5, 0, 0, 3), AnalysisDef{});
  EXPECT_FALSE(s.found);
  EXPECT_NE(s.note.find("cycles"), std::string::npos);
}

}  // namespace
}  // namespace lab
