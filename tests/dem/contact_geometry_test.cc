// tests/dem/contact_geometry_test.cc
// Lens area (Eq. 3) against an independent long-double reference over delta/R = 1e-10 ... 0.5,
// the area law's tangent stiffness (dA/d delta = chord) and its potential (the quadrature of
// LensAreaIntegral against long-double composite Simpson).
#include "dem/contact_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dem {
namespace {

// Reference: the circular-segment form in long double, theta from atan2l of the exact half
// chord, and 2 theta - sin 2 theta by its Taylor series for small angles (a different route
// from the engine's sagitta series).
long double RefXMinusSin(long double x) {
  if (x > 0.5L) return x - sinl(x);
  long double term = x * x * x / 6.0L, sum = 0.0L;
  for (int k = 1; k < 40; ++k) {
    sum += term;
    term *= -x * x / ((2.0L * k + 2.0L) * (2.0L * k + 3.0L));
  }
  return sum;
}
long double RefLensArea(long double r1, long double r2, long double delta) {
  const long double d = r1 + r2 - delta;
  const long double s1 = delta * (2 * r2 - delta) / (2 * d), s2 = delta - s1;
  const long double h = sqrtl(s1 * (2 * r1 - s1));
  const long double t1 = atan2l(h, r1 - s1), t2 = atan2l(h, r2 - s2);
  return 0.5L * r1 * r1 * RefXMinusSin(2 * t1) + 0.5L * r2 * r2 * RefXMinusSin(2 * t2);
}

TEST(LensArea, MatchesLongDoubleReferenceOverTheWholeRange) {
  const double radii[][2] = {{1.0, 1.0}, {1.0, 0.5}, {0.3, 1.0}, {1.0, 0.9}};
  double worst = 0.0;
  for (const auto& r : radii) {
    const double r_min = std::min(r[0], r[1]);
    for (double e = -10.0; e <= std::log10(0.5) + 1e-12; e += 0.05) {
      const double delta = r_min * std::pow(10.0, e);
      const long double ref = RefLensArea(r[0], r[1], delta);
      const double got = LensArea(r[0], r[1], delta);
      const double rel = static_cast<double>(fabsl((got - ref) / ref));
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-12) << "R = " << r[0] << ", " << r[1] << ", delta/R = " << delta / r_min;
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(LensArea, TextbookAcosFormLosesDigitsWhereOursDoesNot) {
  // Guard that the reference is meaningful: the naive formula is off by far more than 1e-12 at
  // delta/R = 1e-8, so a test passing with it would be testing nothing.
  const double r = 1.0, delta = 1e-8, d = 2 * r - delta;
  const double naive = 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
  const long double ref = RefLensArea(r, r, delta);
  EXPECT_GT(std::abs((naive - static_cast<double>(ref)) / static_cast<double>(ref)), 1e-9);
  EXPECT_LT(std::abs((LensArea(r, r, delta) - static_cast<double>(ref)) / static_cast<double>(ref)),
            1e-13);
}

TEST(LensArea, SmallOverlapLimitIsTwoSegmentsOfFourThirdsSqrt2) {
  // A -> (4 sqrt2 / 3) (R_1^2 e_1^{3/2} + R_2^2 e_2^{3/2}); equal disks: e = delta / 2R.
  const double r = 1.0, delta = 1e-9, e = delta / (2 * r);
  const double leading = 2 * (4 * std::sqrt(2.0) / 3) * r * r * std::pow(e, 1.5);
  EXPECT_NEAR(LensArea(r, r, delta) / leading, 1.0, 1e-8);
}

TEST(LensGeometry, ChordIsTheDerivativeOfTheAreaAndBranchesSpanTheCentreDistance) {
  for (double delta : {1e-6, 1e-3, 0.05, 0.3}) {
    const double r1 = 1.0, r2 = 0.6;
    const LensGeometry g = ComputeLens(r1, r2, delta);
    EXPECT_NEAR(g.branch_i + g.branch_j, r1 + r2 - delta, 1e-15);
    const double h = 1e-6 * delta;
    const double dA = (LensArea(r1, r2, delta + h) - LensArea(r1, r2, delta - h)) / (2 * h);
    EXPECT_NEAR(dA / (2 * g.half_chord), 1.0, 1e-6) << "delta = " << delta;
    // Pythagoras for both disks.
    EXPECT_NEAR(g.branch_i * g.branch_i + g.half_chord * g.half_chord, r1 * r1, 1e-14);
    EXPECT_NEAR(g.branch_j * g.branch_j + g.half_chord * g.half_chord, r2 * r2, 1e-14);
  }
}

TEST(LensAreaIntegral, MatchesLongDoubleSimpson) {
  for (double delta : {1e-8, 1e-4, 1e-2, 0.2, 0.5}) {
    const double r1 = 1.0, r2 = 0.7;
    // Simpson in u (delta' = delta u^2) with 20000 intervals, long double.
    const int n = 20000;
    long double sum = 0;
    for (int k = 0; k <= n; ++k) {
      const long double u = static_cast<long double>(k) / n;
      const long double f = RefLensArea(r1, r2, delta * u * u) * 2 * delta * u;
      sum += f * ((k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2));
    }
    const long double ref = sum / (3.0L * n);
    EXPECT_LT(std::abs(LensAreaIntegral(r1, r2, delta) / static_cast<double>(ref) - 1), 1e-13)
        << "delta = " << delta;
  }
}

}  // namespace
}  // namespace dem
