#include "dem/biaxial/estimate.h"

#include <algorithm>
#include <cmath>

namespace biaxial {

Estimate LinearSlope(const std::vector<double>& x, const std::vector<double>& y) {
  Estimate e;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 3) return e;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0) return e;
  const double b = sxy / sxx;
  const double a = my - b * mx;
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double res = y[i] - a - b * x[i];
    ss += res * res;
  }
  e.value = b;
  e.stderr_ = std::sqrt(ss / static_cast<double>(n - 2) / sxx);
  return e;
}

Estimate MeanWithError(const std::vector<double>& v) {
  Estimate e;
  if (v.empty()) return e;
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  e.value = m;
  if (v.size() < 2) return e;
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  e.stderr_ = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return e;
}

}  // namespace biaxial
