// A closed or open interval a value read from a file must lie in.
#pragma once

#include <limits>
#include <string>

namespace rio {

// A closed or open interval a value must lie in; Describe() gives the constraint in words.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range Any() { return {}; }
  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range AtLeast(double a) { return {a, std::numeric_limits<double>::infinity()}; }
  static Range Above(double a) { return {a, std::numeric_limits<double>::infinity(), true}; }
  static Range Between(double a, double b) { return {a, b}; }
  bool Contains(double x) const;
  std::string Describe() const;  // "must be > 0", "must be in [0, 1]"
};

}  // namespace rio
