#include "app/study/convergence_analysis.h"
#include "models/numbers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace app {

namespace {

using models::kNaN;

// Observed order of three rungs a (coarsest), b, c (finest) in the ratio r; NaN when the
// differences do not have the same sign or do not shrink.
double ObservedOrder(const Rung& a, const Rung& b, const Rung& c, double r) {
  const double d1 = a.value - b.value;
  const double d2 = b.value - c.value;
  if (d1 == 0.0 || d2 == 0.0 || (d1 > 0) != (d2 > 0)) return kNaN;
  const double q = d1 / d2;
  if (!(q > 1.0)) return kNaN;
  return std::log(q) / std::log(r);
}

bool Ratio(const Rung& coarse, const Rung& fine, double r) {
  return std::abs(coarse.h / fine.h - r) <= 1e-6 * r;
}

std::string Str(double v) { return models::FormatSignificant(v, 3); }

}  // namespace

std::string ToString(ReferenceKind k) {
  switch (k) {
    case ReferenceKind::kRichardson:
      return "richardson";
    case ReferenceKind::kFinest:
      return "finest";
    case ReferenceKind::kNone:
      return "none";
  }
  return "none";
}

Reference EstimateReference(std::vector<Rung> rungs) {
  std::erase_if(rungs, [](const Rung& g) { return !std::isfinite(g.value) || !(g.h > 0); });
  std::sort(rungs.begin(), rungs.end(), [](const Rung& a, const Rung& b) { return a.h > b.h; });
  Reference ref{ReferenceKind::kNone, kNaN, kNaN, kNaN, "no finished rung"};
  const std::size_t n = rungs.size();
  if (n == 0) return ref;
  ref.kind = ReferenceKind::kFinest;
  ref.value = rungs.back().value;
  ref.stat_error = rungs.back().stat_error;
  if (n < 3) {
    ref.why = "fewer than three rungs";
    return ref;
  }
  const Rung& a = rungs[n - 3];
  const Rung& b = rungs[n - 2];
  const Rung& c = rungs[n - 1];
  const double r = a.h / b.h;
  if (!Ratio(b, c, r)) {
    ref.why = "the three finest steps are not in a constant ratio";
    return ref;
  }
  ref.order = ObservedOrder(a, b, c, r);
  if (!std::isfinite(ref.order)) {
    ref.why = "the differences between the finest rungs change sign or do not shrink";
    return ref;
  }
  if (ref.order < kMinCleanOrder || ref.order > kMaxCleanOrder) {
    ref.why = "observed order " + Str(ref.order) + " outside [" + Str(kMinCleanOrder) + ", " +
              Str(kMaxCleanOrder) + "]";
    return ref;
  }
  const double noise = std::hypot(b.stat_error, c.stat_error);
  if (std::isfinite(noise) && std::abs(b.value - c.value) <= kNoiseSigmas * noise) {
    ref.why = "the finest difference is within " + Str(kNoiseSigmas) +
              " statistical errors (noise, not discretisation)";
    return ref;
  }
  if (n >= 4) {
    const Rung& z = rungs[n - 4];
    const double p2 = Ratio(z, a, r) ? ObservedOrder(z, a, b, r) : kNaN;
    if (!std::isfinite(p2) ||
        std::abs(p2 - ref.order) > kOrderAgreement * std::max(p2, ref.order)) {
      ref.why =
          "the coarser rungs give another order (" + Str(p2) + " against " + Str(ref.order) + ")";
      return ref;
    }
  }
  // Eq.: f(h) = f* + C h^p  =>  f* = f3 + (f3 - f2) / (r^p - 1).
  const double k = 1.0 / (std::pow(r, ref.order) - 1.0);
  ref.kind = ReferenceKind::kRichardson;
  ref.value = c.value + (c.value - b.value) * k;
  ref.stat_error = std::hypot(c.stat_error * (1.0 + k), b.stat_error * k);
  ref.why.clear();
  return ref;
}

double RelativeError(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0.0) return kNaN;
  return std::abs(value - reference) / std::abs(reference);
}

Spread SampleSpread(const std::vector<double>& values) {
  Spread s{kNaN, kNaN, 0};
  double sum = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) {
      sum += v;
      ++s.n;
    }
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
  }
  s.std_dev = std::sqrt(ss / (s.n - 1));
  return s;
}

}  // namespace app
