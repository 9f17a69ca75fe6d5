// dem/contact_geometry.cc
#include "dem/contact_geometry.h"

#include <array>
#include <cmath>

namespace dem {

LensGeometry ComputeLens(double r_i, double r_j, double delta) {
  const double d = r_i + r_j - delta;
  const LensSagittas s = ComputeSagittas(r_i, r_j, delta, d);
  LensGeometry g;
  g.area = r_i * r_i * NormalisedSegmentArea(s.s_i / r_i) +
           r_j * r_j * NormalisedSegmentArea(s.s_j / r_j);
  g.half_chord = std::sqrt(s.s_i * (2.0 * r_i - s.s_i));
  g.branch_i = r_i - s.s_i;
  g.branch_j = r_j - s.s_j;
  return g;
}

namespace {

constexpr int kGaussPoints = 24;

struct GaussLegendre {
  std::array<double, kGaussPoints> x{}, w{};  // nodes and weights on [-1, 1]
};

// Nodes by Newton iteration on P_n (Numerical Recipes gauleg), computed once.
GaussLegendre MakeGaussLegendre() {
  GaussLegendre g;
  const int n = kGaussPoints;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double pp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p1 = 1.0, p2 = 0.0;
      for (int k = 1; k <= n; ++k) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * k - 1.0) * z * p2 - (k - 1.0) * p3) / k;
      }
      pp = n * (z * p1 - p2) / (z * z - 1.0);
      const double z_old = z;
      z = z_old - p1 / pp;
      if (std::abs(z - z_old) < 1e-16) break;
    }
    g.x[i] = -z;
    g.x[n - 1 - i] = z;
    g.w[i] = g.w[n - 1 - i] = 2.0 / ((1.0 - z * z) * pp * pp);
  }
  return g;
}

}  // namespace

double LensAreaIntegral(double r_i, double r_j, double delta) {
  if (delta <= 0.0) return 0.0;
  static const GaussLegendre gl = MakeGaussLegendre();
  // delta' = delta u^2, d delta' = 2 delta u du, u in [0, 1].
  double sum = 0.0;
  for (int k = 0; k < kGaussPoints; ++k) {
    const double u = 0.5 * (gl.x[k] + 1.0);
    sum += gl.w[k] * LensArea(r_i, r_j, delta * u * u) * 2.0 * u;
  }
  return 0.5 * delta * sum;
}

}  // namespace dem
