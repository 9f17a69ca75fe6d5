#include "app/io/range.h"

#include <cmath>
#include <sstream>

namespace rio {

namespace {
std::string FormatNumber(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}
}  // namespace

bool Range::Contains(double x) const {
  if (std::isnan(x)) return false;
  const bool lo_ok = min_open ? x > min : x >= min;
  const bool hi_ok = max_open ? x < max : x <= max;
  return lo_ok && hi_ok;
}

std::string Range::Describe() const {
  const bool has_lo = std::isfinite(min);
  const bool has_hi = std::isfinite(max);
  if (has_lo && has_hi) {
    return "must be in " + std::string(min_open ? "(" : "[") + FormatNumber(min) + ", " +
           FormatNumber(max) + (max_open ? ")" : "]");
  }
  if (has_lo) return std::string("must be ") + (min_open ? "> " : ">= ") + FormatNumber(min);
  if (has_hi) return std::string("must be ") + (max_open ? "< " : "<= ") + FormatNumber(max);
  return "must be a finite number";
}

}  // namespace rio
