// How a command reports a failure that is not bad input (docs/design.md §9). Bad input throws
// rio::InputError (app/io/diagnostics.h) with every diagnostic; anything else throws CommandError.
// main() (app/cli/main.cc) turns either into a one-line reason, the details, and a non-zero exit
// status.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace app {

// A failure that is not bad input: `what()` is the one-line reason, `details` what follows.
class CommandError : public std::runtime_error {
 public:
  explicit CommandError(const std::string& reason, std::string details = {}, int exit_code = 1)
      : std::runtime_error(reason), details_(std::move(details)), exit_code_(exit_code) {}
  const std::string& details() const { return details_; }
  int exit_code() const { return exit_code_; }

 private:
  std::string details_;
  int exit_code_;
};

// Exit status of a run that finished but could not measure some of its results (summary.yaml
// has them as null with the reason); 1 is any other failure, 128 + N a stop by signal N.
inline constexpr int kExitIncomplete = 3;

}  // namespace app
