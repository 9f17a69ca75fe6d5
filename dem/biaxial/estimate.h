// A measured value with its standard error, and the two estimators the per-cycle analysis uses.
#pragma once

#include <limits>
#include <vector>

namespace biaxial {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Estimate {
  double value = kNaN;
  double stderr_ = kNaN;
};

// Ordinary least squares y = a + b x; returns b and its standard error (NaN if under 3 points).
Estimate LinearSlope(const std::vector<double>& x, const std::vector<double>& y);
// Mean and standard error of the mean.
Estimate MeanWithError(const std::vector<double>& v);

}  // namespace biaxial
