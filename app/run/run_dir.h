// The run directory of `ratchet simulate` (docs/design.md §8).
//
//   scene.resolved.yaml  the scene with every default filled in, plus the program version
//   timeseries.csv       one row per sample, appended whole rows at a time (biaxial::SampleRow)
//   cycles.csv           one row per completed cycle (biaxial::CycleRecord), rewritten atomically
//   stages.csv           stage changes (start and end time, how the stage ended)
//   summary.yaml         every result with its error, written atomically at the end
//   checkpoint.bin       the whole state at the last checkpoint (written atomically)
//
// A killed run leaves no truncated file: rows are written whole and flushed, tables and the
// summary are replaced by rename, and `--resume` cuts timeseries.csv back to its length at the
// checkpoint so that no row is lost or duplicated.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "dem/biaxial/cycle_analysis.h"
#include "dem/biaxial/timeseries.h"

namespace app {

struct StageEvent {
  int stage = 0;
  std::string name;
  std::string kind;
  double t_start = 0;  // [t_s]
  double t_end = 0;    // [t_s]
  std::string ended;   // "criteria met", "cycles done", "duration", "max_time reached: ..."
};

std::string CyclesCsv(const std::vector<biaxial::CycleRecord>& cycles);
std::string StagesCsv(const std::vector<StageEvent>& events);

// timeseries.csv's header line and one row, each with its newline (what TimeseriesWriter writes).
std::string TimeseriesHeader();
std::string TimeseriesLine(const biaxial::SampleRow& row);

// Appends time-series rows. Each row is written with one fwrite and flushed, so a kill leaves
// only whole rows; Bytes() is the file length after the last flush, stored in checkpoints.
class TimeseriesWriter {
 public:
  // Creates the file with its header (resume = false), or truncates it to `keep_bytes` and
  // appends (resume = true). Throws std::runtime_error naming the file on failure.
  TimeseriesWriter(const std::string& path, bool resume, std::uint64_t keep_bytes);
  ~TimeseriesWriter();
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  void Append(const biaxial::SampleRow& row);
  std::uint64_t Bytes() const { return bytes_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
};

}  // namespace app
