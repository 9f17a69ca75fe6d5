// Whole-file outputs (summaries, tables, material files) are written atomically: to a temporary
// file beside the target, flushed, then renamed over it, so a killed run never leaves a
// half-written file (DESIGN §8).
#pragma once

#include <string>

namespace rio {

// Throws std::runtime_error naming the path when the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

// Reads a whole file; throws InputError naming the path when it cannot be opened.
std::string ReadWholeFile(const std::string& path);

}  // namespace rio
