// models/numbers.h
// The two number helpers every layer above the engine shares, in one place: the quiet NaN that
// stands for "not measured" before a result is checked, and a number shown to a reader (a
// message, a report, a plot label) with a given count of significant digits. Numbers written to
// data files for other programs use the round-trip form of app/io/csv.h (FormatDouble) instead.
#pragma once

#include <cstdio>
#include <limits>
#include <string>

namespace models {

// "Not measured (yet)": never written as a result; summaries turn it into null with a reason.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// x with `digits` significant digits, as printf's %.*g (and an ostream's default format with
// that precision): 0.000123457, 1.235e+06, 42.
inline std::string FormatSignificant(double x, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace models
