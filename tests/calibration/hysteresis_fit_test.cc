// Hysteresis loops generated from the paper's branch equations (Eqs. 18-19) under the haversine
// load of Eq. 11: exact recovery without noise, recovery within two standard errors with seeded
// noise, and the numerical loop area against the exact integral (B_L + B_U) dsigma^3 / 6.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "calibration/hysteresis_fit.h"
#include "calibration/loop_series.h"
#include "models/hysteresis.h"

namespace calib {
namespace {

// Fig. 8 constants (dsigma = 0.14, P0 = 1e-4 k_n) and a plausible modulus (units of P0).
constexpr double kDsigma = 0.14;
constexpr double kBL = 0.04543;
constexpr double kBU = 0.05554;
constexpr double kMR = 300.0;

struct LoopSpec {
  int cycles = 6;
  int samples_per_cycle = 400;  // even, so that the peak (t = t0/2) is a sample
  int hold_samples = 0;         // isotropic hold (sigma2 = sigma1) before the first cycle
  int truncate_last = 0;        // samples removed from the end (incomplete last cycle)
  double noise = 0.0;           // standard deviation of additive noise on eps2
  unsigned seed = 1;
  double zeta = 0.3;            // eps1 = -zeta eps2 (only gamma = eps2 - eps1 matters)
};

// sigma1 = 1, sigma2 = 1 + d(t), d = (dsigma/2)(1 - cos 2 pi t) (Eq. 11, t0 = 1); gamma from
// gamma* = Eq. 18 on loading, Eq. 19 on unloading, gamma = gamma_0 + gamma_R/2 - gamma* (Eq. 16),
// gamma_R = dsigma / M_R, gamma_0 = 1e-3 (closed loops).
LoopSeries MakeLoops(const LoopSpec& spec) {
  LoopSeries s;
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, spec.noise > 0.0 ? spec.noise : 1.0);
  const double gamma0 = 1e-3, gamma_r = kDsigma / kMR, h = 0.5 * kDsigma;
  auto push = [&](double t, double d, double gamma) {
    const double e2_clean = gamma / (1.0 + spec.zeta);
    const double e1 = -spec.zeta * e2_clean;  // eps2 - eps1 = gamma
    const double e2 = e2_clean + (spec.noise > 0.0 ? noise(rng) : 0.0);
    s.t.push_back(t);
    s.sigma1.push_back(1.0);
    s.sigma2.push_back(1.0 + d);
    s.eps1.push_back(e1);
    s.eps2.push_back(e2);
    s.cycle.push_back(std::floor(t) + 1.0);
  };
  for (int i = 0; i < spec.hold_samples; ++i)
    push(-1.0 + i / double(spec.hold_samples), 0.0, gamma0);
  const int total = spec.cycles * spec.samples_per_cycle + 1 - spec.truncate_last;
  for (int i = 0; i < total; ++i) {
    const int k = i / spec.samples_per_cycle;
    const int j = i % spec.samples_per_cycle;
    const double phase = static_cast<double>(j) / spec.samples_per_cycle;
    const double t = k + phase;
    const double d = 0.5 * kDsigma * (1.0 - std::cos(2.0 * std::numbers::pi * phase));
    const double q = h - d;
    const double inv = 1.0 / kMR;
    const bool loading = j <= spec.samples_per_cycle / 2;
    const double g_star = loading ? models::HysteresisLoading(kBL, inv, q, kDsigma)
                                  : models::HysteresisUnloading(kBU, inv, q, kDsigma);
    push(t, d, gamma0 + 0.5 * gamma_r - g_star);
  }
  return s;
}

TEST(SplitCycles, FindsCompleteCyclesAfterAHoldAndDropsATruncatedOne) {
  LoopSpec spec;
  spec.cycles = 4;
  spec.hold_samples = 50;
  spec.truncate_last = 120;  // the fourth cycle stops during unloading
  const LoopSeries s = MakeLoops(spec);
  const std::vector<Cycle> cycles = SplitCycles(s);
  ASSERT_EQ(cycles.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(cycles[k].label, k + 1);  // from the cycle column at the peak
    EXPECT_EQ(cycles[k].begin, static_cast<std::size_t>(50 + 400 * k));
    EXPECT_EQ(cycles[k].peak, static_cast<std::size_t>(50 + 400 * k + 200));
    EXPECT_EQ(cycles[k].end, static_cast<std::size_t>(50 + 400 * (k + 1)));
  }
  EXPECT_NEAR(InferDeviatorAmplitude(s, cycles), kDsigma, 1e-15);
}

// Seen at t0 = 1000 t_s: the servo lags more in the first cycles after the compression, so the
// deviator undershoots deeper there (-0.026) than later (-0.012), and a trough threshold taken
// from the global minimum found no trough in the later cycles (no cycle at all).
TEST(SplitCycles, FindsEveryCycleWhenAnEarlyCycleUndershootsDeeper) {
  LoopSpec spec;
  spec.cycles = 6;
  LoopSeries s = MakeLoops(spec);
  s.cycle.clear();  // a laboratory record: the cycles are found from the deviator alone
  // Undershoot: sigma1 above sigma2 around each cycle's end, deepest in the first cycle.
  for (std::size_t i = 0; i < s.sigma2.size(); ++i) {
    const double phase = s.t[i] - std::floor(s.t[i]);
    const int k = static_cast<int>(std::floor(s.t[i]));
    const double dip = (k == 0 ? 0.026 : 0.012) * std::exp(-std::pow((phase - 0.95) / 0.03, 2));
    s.sigma1[i] += dip;
  }
  const std::vector<Cycle> cycles = SplitCycles(s);
  // Cycles 2 to 6. The first begins at the isotropic state (deviator 0), above the troughs
  // that follow, and counts as incomplete, as it did before.
  ASSERT_EQ(cycles.size(), 5u);
  // The boundaries are the deepest points of the deviator between peaks (near 0.95 of a cycle).
  auto deepest = [&](std::size_t from, std::size_t to) {
    std::size_t best = from;
    for (std::size_t i = from; i < to; ++i) {
      if (s.sigma2[i] - s.sigma1[i] < s.sigma2[best] - s.sigma1[best]) best = i;
    }
    return best;
  };
  for (int k = 1; k < 6; ++k) {
    const Cycle& c = cycles[static_cast<std::size_t>(k - 1)];
    EXPECT_EQ(c.label, k);  // counted in order without a cycle column
    EXPECT_EQ(c.peak, static_cast<std::size_t>(400 * k + 200));
    const std::size_t begin = deepest(400 * (k - 1) + 200, 400 * k + 200);
    EXPECT_EQ(c.begin, begin);
    EXPECT_NEAR(static_cast<double>(begin), 400.0 * (k - 1) + 380, 5.0);
    EXPECT_EQ(c.end, deepest(400 * k + 200, k < 5 ? 400 * (k + 1) + 200 : s.sigma2.size()));
  }
}

// Noise on a crest that crosses the peak threshold twice makes two peaks with a "trough" near the
// top between them: it is not a cycle boundary, and it must not raise the trough threshold (which
// would split every cycle anywhere).
TEST(SplitCycles, ACrestWithTwoPeaksDoesNotMoveTheCycleBoundaries) {
  LoopSpec spec;
  spec.cycles = 6;
  LoopSeries clean = MakeLoops(spec);
  clean.cycle.clear();  // the trough rule (records without a cycle column)
  LoopSeries s = clean;
  // In cycle 3, pull the crest down below 75 % of the range for a few samples after the peak.
  for (std::size_t i = 2 * 400 + 205; i < 2 * 400 + 215; ++i) s.sigma2[i] = 1.0 + 0.7 * kDsigma;
  const std::vector<Cycle> ref = SplitCycles(clean);
  const std::vector<Cycle> cycles = SplitCycles(s);
  ASSERT_EQ(ref.size(), 6u);
  ASSERT_EQ(cycles.size(), 5u);  // cycle 3, split in two, is incomplete; the others are kept
  // Without a cycle column the labels count the complete cycles in order: match by the peak.
  for (const Cycle& c : cycles) {
    const auto r = std::find_if(ref.begin(), ref.end(), [&](const Cycle& x) { return x.peak == c.peak; });
    ASSERT_NE(r, ref.end());
    EXPECT_EQ(c.begin, r->begin);
    EXPECT_EQ(c.end, r->end);
  }
}

// With the lab's cycle column the boundaries are the lab's own: the undershooting series above
// gives all six cycles (the first included), and a first cycle that overshoots far above the
// others (0.284 against 0.202: the later peaks stay under 75 % of the whole range, so the trough
// rule finds one peak) hides none of them.
TEST(SplitCycles, ACycleColumnGivesTheLabsOwnCycles) {
  LoopSpec spec;
  spec.cycles = 6;
  spec.hold_samples = 50;
  LoopSeries s = MakeLoops(spec);
  for (std::size_t i = 0; i < s.sigma2.size(); ++i) {
    if (s.t[i] >= 0.0 && s.t[i] < 1.0) s.sigma2[i] = 1.0 + (s.sigma2[i] - 1.0) * 0.284 / 0.202;
  }
  LoopSeries no_column = s;
  no_column.cycle.clear();
  EXPECT_LE(SplitCycles(no_column).size(), 1u);
  const std::vector<Cycle> cycles = SplitCycles(s);
  ASSERT_EQ(cycles.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(cycles[k].label, k + 1);
    EXPECT_EQ(cycles[k].begin, static_cast<std::size_t>(50 + 400 * k));
    EXPECT_EQ(cycles[k].peak, static_cast<std::size_t>(50 + 400 * k + 200));
    EXPECT_EQ(cycles[k].end, static_cast<std::size_t>(50 + 400 * (k + 1)));
  }
}

TEST(SplitCycles, RefusesASeriesWithoutCycles) {
  LoopSeries s;
  s.sigma1 = {1, 1, 1, 1};
  s.sigma2 = {1, 1, 1, 1};
  s.eps1 = {0, 0, 0, 0};
  s.eps2 = {0, 0, 0, 0};
  EXPECT_THROW(SplitCycles(s), std::invalid_argument);
}

TEST(ScaleCycle, MapsTheCycleOntoTheScaledVariablesOfEqs16And17) {
  const LoopSeries s = MakeLoops({});
  const std::vector<Cycle> cycles = SplitCycles(s);
  const ScaledLoop l = ScaleCycle(s, cycles[0], kDsigma);
  EXPECT_NEAR(l.gamma_R, kDsigma / kMR, 1e-15);
  EXPECT_NEAR(l.M_R_eq14, kMR, 1e-9);
  // Loading starts at q* = +h and ends at the peak, q* = -h (Fig. 8).
  EXPECT_NEAR(l.q_loading.front(), 0.5 * kDsigma, 1e-15);
  EXPECT_NEAR(l.q_loading.back(), -0.5 * kDsigma, 1e-15);
  EXPECT_NEAR(l.gamma_star_loading.front(), 0.5 * l.gamma_R, 1e-15);
  EXPECT_NEAR(l.gamma_star_loading.back(), -0.5 * l.gamma_R, 1e-15);
  EXPECT_EQ(l.q_loading.size(), 201u);
  EXPECT_EQ(l.q_unloading.size(), 200u);
}

TEST(LoopArea, EqualsTheExactIntegralOfTheBranchesNotThePaperEq20) {
  LoopSpec spec;
  spec.samples_per_cycle = 2000;
  const LoopSeries s = MakeLoops(spec);
  const std::vector<Cycle> cycles = SplitCycles(s);
  const double exact = models::HysteresisAreaExact(kBL, kBU, kDsigma);  // 4.618e-5 (docs/design.md §4)
  EXPECT_NEAR(exact, 4.618e-5, 1e-8);
  for (const Cycle& c : cycles) {
    const double area = LoopArea(s, c.begin, c.end);
    // Trapezoid error O(1/N^2) of a smooth closed curve: ~1e-6 relative at N = 2000.
    EXPECT_NEAR(area / exact, 1.0, 1e-5) << "cycle " << c.label;
    EXPECT_GT(std::abs(area / models::HysteresisAreaPaperEq20(kBL, kBU, kDsigma) - 1.0), 0.19);
  }
}

TEST(FitHysteresis, RecoversTheBranchConstantsExactlyWithoutNoise) {
  const LoopSeries s = MakeLoops({});
  HysteresisOptions options;  // dsigma inferred, window = second half
  const HysteresisResult r = FitHysteresis(s, options);
  EXPECT_TRUE(r.dsigma_inferred);
  EXPECT_NEAR(r.dsigma, kDsigma, 1e-14);
  ASSERT_EQ(r.cycles.size(), 6u);
  EXPECT_EQ(r.first_cycle, 4);
  EXPECT_EQ(r.last_cycle, 6);
  EXPECT_EQ(r.window_cycles, 3);
  for (const HysteresisVariant* v :
       {&r.shared, &r.fixed_mr, &r.cycles[0].shared, &r.cycles[0].fixed_mr}) {
    ASSERT_TRUE(v->fit.accepted) << v->fit.refusal;
    EXPECT_NEAR(v->B_L / kBL, 1.0, 1e-8);
    EXPECT_NEAR(v->B_U / kBU, 1.0, 1e-8);
    EXPECT_NEAR(v->M_R / kMR, 1.0, 1e-8);
    EXPECT_NEAR(v->A_H_fit / models::HysteresisAreaExact(kBL, kBU, kDsigma), 1.0, 1e-8);
    EXPECT_NEAR(v->A_H_paper_eq20 / v->A_H_fit, 1.25, 1e-12);
    EXPECT_GT(v->fit.r2, 1.0 - 1e-12);
  }
  EXPECT_EQ(r.fixed_mr.M_R_stderr, 0.0);  // held at Eq. 14
  EXPECT_EQ(r.shared.fit.num_residuals, 3 * 401);
  EXPECT_EQ(r.shared.fit.residual_space, ResidualSpace::kLinear);
  EXPECT_NEAR(r.M_R_eq14 / kMR, 1.0, 1e-9);
  EXPECT_NEAR(r.A_H_loop / r.shared.A_H_fit, 1.0, 1e-3);  // trapezoid at 400 samples
}

TEST(FitHysteresis, HonoursAGivenAmplitudeAndWindow) {
  const LoopSeries s = MakeLoops({});
  HysteresisOptions options;
  options.dsigma = kDsigma;
  options.first_cycle = 2;
  options.last_cycle = 3;
  const HysteresisResult r = FitHysteresis(s, options);
  EXPECT_FALSE(r.dsigma_inferred);
  EXPECT_EQ(r.window_cycles, 2);
  options.first_cycle = 10;
  options.last_cycle = 12;
  EXPECT_THROW(FitHysteresis(s, options), std::invalid_argument);
}

TEST(FitHysteresis, LeavesOutACycleWithoutRecoveredStrainAndSaysSo) {
  LoopSeries s = MakeLoops({});
  // Cycle 2 (samples 400..800) made rigid: gamma constant, gamma_R = 0.
  for (std::size_t i = 401; i <= 800; ++i) {
    s.eps1[i] = s.eps1[400];
    s.eps2[i] = s.eps2[400];
  }
  const HysteresisResult r = FitHysteresis(s, {});
  ASSERT_EQ(r.cycles.size(), 5u);
  EXPECT_EQ(r.cycles[1].loop.label, 3);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], ::testing::HasSubstr("cycle 2 left out"));
}

// z-score of an estimate against the truth.
double Z(double estimate, double stderr_, double truth) { return (estimate - truth) / stderr_; }

TEST(FitHysteresis, RecoversTheConstantsWithinTwoStandardErrorsWithNoise) {
  LoopSpec spec;
  spec.noise = 2e-6;  // ~1 % of the branch amplitude B h^2 ~ 2.5e-4
  // One draw: |z| > 2 happens 4.6 % of the time for an unbiased estimate (seed 7 gives z = 2.02
  // for B_L); the rate itself is checked by the coverage test below (77/80 inside at the time
  // of writing, against 9/80 for the Eq. 16 centre).
  spec.seed = 1;
  const LoopSeries s = MakeLoops(spec);
  HysteresisOptions options;
  options.centre = LoopCentre::kFitted;  // the Eq. 16 centre would carry the noise of 2 samples
  const HysteresisResult r = FitHysteresis(s, options);
  ASSERT_TRUE(r.shared.fit.accepted) << r.shared.fit.refusal;
  EXPECT_LE(std::abs(Z(r.shared.B_L, r.shared.B_L_stderr, kBL)), 2.0);
  EXPECT_LE(std::abs(Z(r.shared.B_U, r.shared.B_U_stderr, kBU)), 2.0);
  EXPECT_LE(std::abs(Z(r.shared.M_R, r.shared.M_R_stderr, kMR)), 2.0);
  // The standard errors are of the size the noise implies, not vacuous.
  EXPECT_LT(r.shared.B_L_stderr / kBL, 0.01);
  EXPECT_LT(r.shared.B_U_stderr / kBU, 0.01);
}

// Coverage over many seeds: the nominal 95.4 % of |z| <= 2 should hold for the per-cycle fits
// when the centre is estimated; with the two-sample Eq. 16 centre it does not (the bias the
// header of hysteresis_fit.h describes), which is why kFitted exists.
TEST(FitHysteresis, StandardErrorsHaveNominalCoverageWithAFittedCentre) {
  int inside_fitted = 0, inside_eq16 = 0, total = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    LoopSpec spec;
    spec.cycles = 4;
    spec.noise = 2e-6;
    spec.seed = seed;
    const LoopSeries s = MakeLoops(spec);
    HysteresisOptions fitted;
    fitted.centre = LoopCentre::kFitted;
    HysteresisOptions eq16;
    const HysteresisResult a = FitHysteresis(s, fitted);
    const HysteresisResult b = FitHysteresis(s, eq16);
    for (std::size_t k = 0; k < a.cycles.size(); ++k) {
      const HysteresisVariant& va = a.cycles[k].shared;
      const HysteresisVariant& vb = b.cycles[k].shared;
      inside_fitted += std::abs(Z(va.B_L, va.B_L_stderr, kBL)) <= 2.0;
      inside_fitted += std::abs(Z(va.B_U, va.B_U_stderr, kBU)) <= 2.0;
      inside_eq16 += std::abs(Z(vb.B_L, vb.B_L_stderr, kBL)) <= 2.0;
      inside_eq16 += std::abs(Z(vb.B_U, vb.B_U_stderr, kBU)) <= 2.0;
      total += 2;
    }
  }
  EXPECT_GE(inside_fitted, static_cast<int>(0.85 * total)) << inside_fitted << "/" << total;
  EXPECT_LT(inside_eq16, static_cast<int>(0.85 * total)) << inside_eq16 << "/" << total;
}

}  // namespace
}  // namespace calib
