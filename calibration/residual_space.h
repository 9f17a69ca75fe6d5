// The space in which residuals are formed, recorded with every fit (docs/design.md §5).
//   log     r = ln y_obs - ln f(x; p)   relative errors; right for moduli and strain rates
//                                       spanning decades (a power law becomes linear)
//   linear  r = y_obs - f(x; p)         absolute errors; right for polynomials and loop branches
#pragma once

#include <cmath>
#include <optional>
#include <string>

namespace calib {

enum class ResidualSpace { kLog, kLinear };

// "log" / "linear"; nullopt for anything else.
std::optional<ResidualSpace> ResidualSpaceFromString(const std::string& s);
std::string ToString(ResidualSpace s);

// The residual of one observation y > 0 (log) or any y (linear) against the model value f, for
// use inside Ceres functors (T = double or Jet). False (a failed evaluation, which makes Ceres
// reject the step) when f <= 0 in log space.
template <typename T>
bool SpaceResidual(ResidualSpace space, double observed, const T& model, T* residual) {
  using std::log;
  if (space == ResidualSpace::kLog) {
    if (!(model > T(0.0))) return false;
    *residual = std::log(observed) - log(model);
  } else {
    *residual = observed - model;
  }
  return true;
}

// The observation as it enters R^2: ln y in log space, y in linear space.
inline double InSpace(ResidualSpace space, double observed) {
  return space == ResidualSpace::kLog ? std::log(observed) : observed;
}

}  // namespace calib
