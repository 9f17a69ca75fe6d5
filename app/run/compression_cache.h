// Shared compressions (issue 14; docs/sweeps.md, "Shared compressions"): runs whose scenes agree
// up to their first loading stage start from one compressed packing, computed once and kept in
// a cache directory (a sweep keeps it in DIR/compressions/), so that a sweep over cyclic-stage
// keys (dsigma, period, cycles) compresses once per packing instead of once per member.
//
// The key. The shared part of a run is its leading compression and hold stages, up to the first
// loading stage (any other kind: cyclic). Its key is the FNV-1a hash (dem/state_hash.h) of a
// text holding everything the state at the start of that stage depends on: the resolved scene
// (app/formats/scene_file.h) cut to the leading stages, with the scene's name, the stage names,
// the analysis block and every output key but `output.sample_interval` (the rows of
// timeseries.csv during the compression and the steps its health checks run at) set to their
// defaults; the bytes of a `sample.file`; and the program version. Not the time step of the
// first loading stage: the entry records the one in force when its state was saved, and a run
// of another time step restores it with BiaxialTest::RestoreSavedAt. The first loading stage's
// integrator is in the text when it differs from the compression's (the state is saved after
// the switch). The whole text is stored
// in the entry and compared on reading, so a hash collision cannot pass.
//
// The entry DIR/<key>.bin is a run checkpoint (app/run/checkpoint_file.h: CRC-32 framed) whose
// body holds the key text, the rows of timeseries.csv up to the loading stage and the test's
// state there (biaxial::BiaxialTest::Save), taken at the same step boundary as the checkpoint a
// run writes at the end of its compression. A run that starts from it restores that state and
// those rows and continues: its cycles.csv, timeseries.csv, stages.csv and summary.yaml are
// those of the run done alone, bit for bit, but for run.wall_time_s (which counts the
// compression's own wall time, as measured when it was computed).
//
// Concurrency. One compression per key: the computing run holds flock(2) on DIR/<key>.lock
// (threads of one process and processes such as MPI ranks wait on it alike), and the entry is
// written by rename, so a reader never sees a partial file. An entry that cannot be used
// (truncated, checksum, another key, a state the engine refuses) is reported as a warning
// naming the file and why, and computed again.
#pragma once

#include <optional>
#include <string>

#include "dem/biaxial/definition.h"
#include "dem/biaxial/driver.h"

namespace app {

struct CompressionKey {
  std::size_t stages = 0;  // leading stages shared (the index of the first loading stage)
  std::string text;        // what the packing depends on (see above)
  std::string hex;         // 16 hex digits of FNV-1a(text): the entry's file name
};

// The key of the scene's shared part, or nothing when it has none: no leading compression or
// hold stage, or no loading stage after them. Throws rio::InputError when a sample.file cannot
// be read.
std::optional<CompressionKey> SharedCompressionKey(const biaxial::BiaxialDef& def);

struct SharedCompression {
  std::string entry_path;  // DIR/<key>.bin
  bool computed = false;   // computed now for this run (false: read from the cache)
  double wall_time_s = 0;  // the compression's own wall time [s]
  std::string timeseries;  // timeseries.csv up to the loading stage (header included)
};

// Puts `test` (freshly built from `def`) at the start of its first loading stage from the
// cache entry of `key` in `cache_dir`, computing the entry first when it is missing or
// unusable (waiting while another thread or process computes it). Returns nothing when a stop
// signal came first (with `handle_signals`, app/run/stop_signals.h): no entry is written and
// `test` is unchanged. Throws what the compression throws (biaxial::RunError, ...) and
// CommandError on I/O failures.
std::optional<SharedCompression> StartFromSharedCompression(const biaxial::BiaxialDef& def,
                                                            const CompressionKey& key,
                                                            const std::string& cache_dir,
                                                            bool handle_signals,
                                                            biaxial::BiaxialTest* test);

// The run directory's record of where its packing came from (compression_cache.yaml).
std::string CompressionRecordYaml(const CompressionKey& key, const SharedCompression& c);

}  // namespace app
