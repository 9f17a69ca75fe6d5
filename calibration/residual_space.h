// The space in which residuals are formed, recorded with every fit (DESIGN §5).
//   log     r = ln y_obs - ln f(x; p)   relative errors; right for moduli and strain rates
//                                       spanning decades (a power law becomes linear)
//   linear  r = y_obs - f(x; p)         absolute errors; right for polynomials and loop branches
#pragma once

#include <optional>
#include <string>

namespace calib {

enum class ResidualSpace { kLog, kLinear };

// "log" / "linear"; nullopt for anything else.
std::optional<ResidualSpace> ResidualSpaceFromString(const std::string& s);
std::string ToString(ResidualSpace s);

}  // namespace calib
