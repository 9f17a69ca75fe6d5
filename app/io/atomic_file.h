// Whole-file outputs (summaries, tables, material files) are written atomically: to a temporary
// file beside the target, flushed, then renamed over it, so a killed run never leaves a
// half-written file (docs/design.md §8).
#pragma once

#include <cstdint>
#include <string>

namespace rio {

// Largest input file read whole [bytes] unless a reader says otherwise: tables and time series
// of long runs stay far below it; /dev/zero or a mistaken disk image are refused at once.
constexpr std::uint64_t kMaxInputBytes = 2ull << 30;

// Throws std::runtime_error naming the path when the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

// Reads a whole input file. Throws InputError naming the path when it cannot be opened, is not
// a regular file (a directory, /dev/zero, a pipe) or is larger than `max_bytes`.
std::string ReadWholeFile(const std::string& path, std::uint64_t max_bytes = kMaxInputBytes);

}  // namespace rio
