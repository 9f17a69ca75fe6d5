// dem/contact_geometry.h
// Geometry of two overlapping disks (paper Sec. II, Eq. 3; docs/design.md §1): the exact lens area A, the
// chord-midpoint contact point and the branch lengths, and the potential of the overlap-area law.
//
// Two disks of radii R_i, R_j [m] whose centres are d = R_i + R_j - delta apart overlap in a lens.
// The chord cuts disk i at height s_i above its rim ("sagitta"); exact, cancellation-free forms are
//
//   s_i = delta (2 R_j - delta) / (2 d),    s_j = delta (2 R_i - delta) / (2 d),    s_i + s_j =
//   delta h^2 = s_i (2 R_i - s_i)                 (half chord length h, the same seen from both
//   disks) l_i = R_i - s_i,  l_j = R_j - s_j       (centre -> chord midpoint; l_i + l_j = d)
//
// and A = R_i^2 S(s_i / R_i) + R_j^2 S(s_j / R_j) with the normalised segment area
//
//   S(e) = acos(1 - e) - (1 - e) sqrt(2e - e^2) = integral_0^e 2 sqrt(2x - x^2) dx.
//
// The textbook acos form loses about 2 log10(1/theta) digits to cancellation (at delta/R = 1e-10 it
// keeps ~6). We use instead: for e < kSegmentSeriesLimit the series
//   S(e) = 2 sqrt(2) e^{3/2} sum_k c_k e^k,  c_k = binom(1/2, k) (-1/2)^k / (k + 3/2)
// (integrate sqrt(2x) (1 - x/2)^{1/2} term by term; one sqrt, no acos), and otherwise
// S = (2 theta - sin 2 theta) / 2 with theta = atan2(h, R - s), where the cancellation is mild.
// Both are accurate to a few ulp (tests/dem/contact_geometry_test.cc checks 1e-12 against long
// double over delta/R = 1e-10 ... 0.5).
//
// The tangent stiffness of the area law follows from dA/d(delta) = 2 h (the chord length).
#pragma once

#include <array>
#include <cmath>

namespace dem {

// Below this normalised sagitta the series is used; 14 terms reach 1e-17 relative there.
inline constexpr double kSegmentSeriesLimit = 0.1;
inline constexpr int kSegmentSeriesTerms = 14;

namespace internal {
constexpr std::array<double, kSegmentSeriesTerms> SegmentSeriesCoefficients() {
  std::array<double, kSegmentSeriesTerms> c{};
  double binom = 1.0;     // binom(1/2, k)
  double pow_half = 1.0;  // (-1/2)^k
  for (int k = 0; k < kSegmentSeriesTerms; ++k) {
    c[k] = 2.0 * 1.4142135623730950488 * binom * pow_half / (k + 1.5);
    binom *= (0.5 - k) / (k + 1);
    pow_half *= -0.5;
  }
  return c;
}
inline constexpr std::array<double, kSegmentSeriesTerms> kSegmentSeries =
    SegmentSeriesCoefficients();
}  // namespace internal

namespace internal {
// Horner evaluation of the first kTerms series terms: e^{3/2} sum_{k<kTerms} c_k e^k.
template <int kTerms>
inline double SegmentSeries(double e) {
  double p = kSegmentSeries[kTerms - 1];
  for (int k = kTerms - 2; k >= 0; --k) p = p * e + kSegmentSeries[k];
  return e * std::sqrt(e) * p;
}
}  // namespace internal

// Normalised circular-segment area S(e) = A_segment / R^2 for normalised sagitta e = s / R in
// [0, 2]. Accurate to a few ulp over the whole range. The series is truncated where the next
// term is below 1e-17 relative (term ratio ~ e/2): 6 terms for e < 2e-3 (the usual DEM range
// delta/R ~ 1e-5 ... 1e-2), 9 for e < 2e-2, 14 below kSegmentSeriesLimit.
inline double NormalisedSegmentArea(double e) {
  if (e < 2e-3) return internal::SegmentSeries<6>(e);
  if (e < 2e-2) return internal::SegmentSeries<9>(e);
  if (e < kSegmentSeriesLimit) return internal::SegmentSeries<kSegmentSeriesTerms>(e);
  const double theta = std::atan2(std::sqrt(e * (2.0 - e)), 1.0 - e);
  return theta - 0.5 * std::sin(2.0 * theta);
}

struct LensGeometry {
  double area = 0.0;        // A [m^2]
  double half_chord = 0.0;  // h [m]; the chord length 2h is dA/d(delta)
  double branch_i = 0.0;    // l_i: distance from centre i to the chord midpoint [m]
  double branch_j = 0.0;    // l_j [m]
};

// Sagittas and branch lengths only (cheap; no area). d = R_i + R_j - delta [m].
struct LensSagittas {
  double s_i, s_j;  // [m]
};
inline LensSagittas ComputeSagittas(double /*r_i*/, double r_j, double delta, double d) {
  const double inv_2d = 0.5 / d;
  const double s_i = delta * (2.0 * r_j - delta) * inv_2d;
  return {s_i, delta - s_i};
}

// Lens area only, given the centre distance d too (the kernel knows both).
inline double LensArea(double r_i, double r_j, double delta, double d) {
  const LensSagittas s = ComputeSagittas(r_i, r_j, delta, d);
  return r_i * r_i * NormalisedSegmentArea(s.s_i / r_i) +
         r_j * r_j * NormalisedSegmentArea(s.s_j / r_j);
}

// Lens area from the overlap alone, 0 <= delta <= 2 min(R_i, R_j) [m].
inline double LensArea(double r_i, double r_j, double delta) {
  return LensArea(r_i, r_j, delta, r_i + r_j - delta);
}

// Full lens geometry for an overlap delta > 0.
LensGeometry ComputeLens(double r_i, double r_j, double delta);

// integral_0^delta A(delta') d delta' [m^3]: the elastic energy of the overlap-area law
// f_n = k_n A / L_c (Eq. 3) is U = (k_n / L_c) * this. Computed by 24-point Gauss-Legendre in
// u = sqrt(delta'/delta), which removes the delta^{3/2} branch point so that the integrand is
// analytic; relative error < 1e-14 for delta/R <= 0.5 (tested against long double Simpson).
double LensAreaIntegral(double r_i, double r_j, double delta);

}  // namespace dem
