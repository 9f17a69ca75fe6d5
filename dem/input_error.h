// dem/input_error.h
// The one exception type the engine throws, at construction/load time only (never inside Step()).
// It carries every diagnostic found, one per line, so that users can fix them together
// (STYLE Part 2 §6).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace dem {

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> diagnostics)
      : std::runtime_error(Join(diagnostics)), diagnostics_(std::move(diagnostics)) {}
  const std::vector<std::string>& diagnostics() const { return diagnostics_; }

 private:
  static std::string Join(const std::vector<std::string>& d) {
    std::string s;
    for (std::size_t k = 0; k < d.size(); ++k) {
      if (k) s += '\n';
      s += d[k];
    }
    return s;
  }
  std::vector<std::string> diagnostics_;
};

}  // namespace dem
