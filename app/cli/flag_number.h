// Numeric command-line flags through the same conversion as every numeric key (rio::CheckNumber):
// the whole text is a finite number inside the documented range, and an integer flag is a whole
// number that fits its type, checked before CLI11 converts it. The message names the flag:
//   ratchet: error: --jobs: must be >= 1, got -1
//
//   cmd->add_option("--jobs", jobs, "...")->check(app::FlagNumber<int>(rio::Range::AtLeast(1)));
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <type_traits>

#include "app/io/number.h"
#include "app/io/range.h"

namespace app {

template <typename T>
CLI::Validator FlagNumber(const rio::Range& range) {
  constexpr bool whole = std::is_integral_v<T>;
  CLI::Validator v(
      [range](std::string& text) {
        double value = 0;
        return rio::CheckNumber(text, range, whole, whole ? rio::WholeMin<T>() : 0.0,
                                whole ? rio::WholeMax<T>() : 0.0, &value);
      },
      range.Describe(), "NUMBER");
  return v;
}

}  // namespace app
