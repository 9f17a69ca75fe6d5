// Diagnostics for bad user input: every problem names the file, the line (and column where
// known) and the key path or column, and all problems found in one pass are reported together.
//
// Format (1-based line and column, as editors count):
//   scenes/biaxial.yaml:23:15: material.friction: must be >= 0, got -0.3
//   data/table.csv:7: column 'M_R': not a number, got 'abc'
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace rio {

struct Diagnostic {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
  std::string where;    // key path (`stages[2].until`) or column (`column 'M_R'`)
  std::string message;  // what is wrong, with the value that was found

  std::string ToString() const;
};

// The one exception type for bad input. what() is every diagnostic, one per line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  InputError(std::string file, std::string message);  // one diagnostic with no position
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// Collects diagnostics; Throw() raises them together if there are any.
class DiagnosticList {
 public:
  void Add(Diagnostic d) { items_.push_back(std::move(d)); }
  void Add(const std::string& file, int line, int column, std::string where, std::string message) {
    items_.push_back({file, line, column, std::move(where), std::move(message)});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  void ThrowIfAny() const {
    if (!items_.empty()) throw InputError(items_);
  }

 private:
  std::vector<Diagnostic> items_;
};

// "did you mean" helper: the candidate closest to `word` by edit distance, or "" if none is
// close (distance > max(2, |word| / 3)).
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace rio
