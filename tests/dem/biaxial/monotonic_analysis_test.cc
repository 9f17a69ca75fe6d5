// The strength, stiffness and dilatancy read from a monotonic stage's samples
// (dem/biaxial/monotonic_analysis.h), on synthetic curves whose answers are known exactly.
#include "dem/biaxial/monotonic_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace biaxial {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Points at eps_a = 0, 1e-4, ..., 0.1 with sigma_1 = 1, the deviator q(eps_a) and the
// volumetric strain eps_v(eps_a) given.
std::vector<MonotonicPoint> Curve(const std::function<double(double)>& q,
                                  const std::function<double(double)>& eps_v) {
  std::vector<MonotonicPoint> pts;
  for (int k = 0; k <= 1000; ++k) {
    MonotonicPoint p;
    p.stage = 1;
    p.eps_a = 1e-4 * k;
    p.eps_v = eps_v(p.eps_a);
    p.sigma1 = 1.0;
    p.q = q(p.eps_a);
    p.p = 1.0 + 0.5 * p.q;
    p.friction_angle = std::asin(p.q / (2.0 * p.p)) * kDeg;
    p.inertial_number = InertialNumber(1e-6, p.p * 1e-4);
    pts.push_back(p);
  }
  return pts;
}

double AngleOf(double q) { return std::asin(q / (2.0 + q)) * kDeg; }

TEST(MonotonicAnalysis, APeakThenSofteningToAResidualStateIsMeasuredExactly) {
  // q rises linearly (E = 100 P0) to 2 P0 at eps_a = 0.02, stays there to 0.03 (wider than the
  // running mean's +- 0.0025, so the smoothed peak is exact), falls linearly to 1.2 P0 at 0.06,
  // then stays; eps_v = -s gamma (sin psi = s) up to 0.06, then constant (critical state).
  const double E = 100, s = 0.3;
  auto q = [&](double e) {
    if (e <= 0.02) return E * e;
    if (e <= 0.03) return 2.0;
    if (e <= 0.06) return 2.0 - 0.8 * (e - 0.03) / 0.03;
    return 1.2;
  };
  // gamma = 2 eps_a - eps_v and eps_v = -s gamma give eps_v = -2 s eps_a / (1 - s).
  auto ev = [&](double e) { return -2.0 * s * std::min(e, 0.06) / (1.0 - s); };
  const MonotonicResult r = AnalyseMonotonic(Curve(q, ev));
  EXPECT_EQ(r.stage, 1);
  EXPECT_NEAR(r.friction_angle_peak, AngleOf(2.0), 1e-9) << r.peak_reason;
  EXPECT_GE(r.axial_strain_at_peak, 0.0225 - 1e-12);  // on the plateau, inside the smoothing
  EXPECT_LE(r.axial_strain_at_peak, 0.0275 + 1e-12);
  EXPECT_NEAR(r.q_peak, 2.0, 1e-9);
  EXPECT_TRUE(r.final_window_steady);
  EXPECT_NEAR(r.friction_angle_residual.value, AngleOf(1.2), 1e-9) << r.residual_reason;
  EXPECT_NEAR(r.E50, E, 1e-6) << r.E50_reason;
  EXPECT_NEAR(r.initial_modulus.value, E, 1e-6) << r.initial_modulus_reason;
  EXPECT_NEAR(r.dilatancy_angle_peak.value, std::asin(s) * kDeg, 1e-6)
      << r.dilatancy_peak_reason;
  EXPECT_NEAR(r.dilatancy_angle_residual.value, 0.0, 1e-9) << r.dilatancy_residual_reason;
  EXPECT_NEAR(r.axial_strain, 0.1, 1e-12);
  EXPECT_NEAR(r.inertial_number_max, InertialNumber(1e-6, 1e-4), 1e-15);  // at p = P0
  EXPECT_EQ(r.sigma1_error_max, 0.0);
}

TEST(MonotonicAnalysis, ACurveStillRisingAtTheEndHasNoPeakAndNoResidual) {
  // Hardening with a strain scale of half the test: at eps_a = 0.1 q still grows by 16 % over
  // the last fifth.
  auto q = [](double e) { return 2.0 * (1.0 - std::exp(-e / 0.05)); };
  auto ev = [](double e) { return 0.2 * e; };  // contracting
  const MonotonicResult r = AnalyseMonotonic(Curve(q, ev));
  EXPECT_FALSE(std::isfinite(r.friction_angle_peak));
  EXPECT_NE(r.peak_reason.find("no peak"), std::string::npos) << r.peak_reason;
  EXPECT_NE(r.peak_reason.find("raise axial_strain"), std::string::npos) << r.peak_reason;
  EXPECT_FALSE(std::isfinite(r.axial_strain_at_peak));
  EXPECT_FALSE(r.final_window_steady);
  EXPECT_FALSE(std::isfinite(r.friction_angle_residual.value));
  EXPECT_NE(r.residual_reason.find("still rises"), std::string::npos) << r.residual_reason;
  EXPECT_FALSE(std::isfinite(r.E50));
  EXPECT_FALSE(r.E50_reason.empty());
  EXPECT_FALSE(std::isfinite(r.dilatancy_angle_peak.value));
  // The initial tangent exists without a peak: the slope up to 20 % of the largest q - q0
  // (the exact tangent at 0 is 40 P0; over eps_a < 0.0095 the least-squares slope is about the
  // tangent at the middle, 40 exp(-0.095) = 36.4).
  EXPECT_NEAR(r.initial_modulus.value, 36.4, 0.3);
  EXPECT_LT(r.initial_modulus.value, 40.0);
  // A contracting sample: psi < 0 (gamma = 1.8 eps_a, sin psi = -0.2 / 1.8).
  EXPECT_NEAR(r.dilatancy_angle_residual.value, std::asin(-0.2 / 1.8) * kDeg, 1e-9);
}

TEST(MonotonicAnalysis, ANoisyPlateauHasAPeakAndAResidual) {
  // Fast hardening to 1.5 P0, then fluctuations of +- 0.01 P0 from sample to sample and of
  // +- 0.05 P0 over a few per mille of strain (as a small sample's rearrangements give): the
  // running mean and the block means see through both.
  auto q = [](double e) {
    return 1.5 * (1.0 - std::exp(-e / 0.004)) + 0.01 * std::sin(e * 1.7e4) +
           0.05 * std::sin(e * 2.3e3);
  };
  auto ev = [](double) { return 0.0; };
  const MonotonicResult r = AnalyseMonotonic(Curve(q, ev));
  ASSERT_TRUE(std::isfinite(r.friction_angle_peak)) << r.peak_reason;
  EXPECT_NEAR(r.friction_angle_peak, AngleOf(1.5), 0.3);
  EXPECT_TRUE(r.final_window_steady);
  EXPECT_NEAR(r.friction_angle_residual.value, AngleOf(1.5), 0.3) << r.residual_reason;
  EXPECT_LT(r.friction_angle_residual.stderr_, 0.3);
  EXPECT_NEAR(r.dilatancy_angle_residual.value, 0.0, 1e-9);
}

TEST(MonotonicAnalysis, TooFewSamplesMeasureNothing) {
  std::vector<MonotonicPoint> two(2);
  const MonotonicResult r = AnalyseMonotonic(two);
  EXPECT_EQ(r.stage, -1);
  EXPECT_FALSE(std::isfinite(r.friction_angle_peak));
  EXPECT_FALSE(r.peak_reason.empty());
}

TEST(MonotonicAnalysis, TheLastMonotonicStageIsAnalysed) {
  std::vector<MonotonicPoint> all(5);
  all[0].stage = all[1].stage = 1;
  all[2].stage = all[3].stage = all[4].stage = 3;
  EXPECT_EQ(LastMonotonicStage(all).size(), 3u);
  EXPECT_TRUE(LastMonotonicStage({}).empty());
}

}  // namespace
}  // namespace biaxial
