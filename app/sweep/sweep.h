// `ratchet sweep`: the members of a sweep (app/sweep/definition.h) run in parallel, each into its own run
// directory DIR/members/<id>/ (docs/design.md §8), with DIR/index.csv listing every member's axis
// values, status and summary figures, and DIR/sweep.resolved.yaml. The logic lives here (in
// ratchet_app) so that `ratchet demo` and `ratchet calibrate SWEEP_DIR` can drive it and tests
// can call it.
//
// Results do not depend on the number of threads or MPI ranks: each member is deterministic and
// the index lists members in definition order. index.csv is rewritten atomically whenever a
// member finishes. One member's failure is recorded in the index (`failed: <reason>`) and does
// not stop the others.
//
// Under `mpirun` (when built with RATCHET_MPI) the members are dealt round-robin over the ranks
// by index; each rank runs its share with its own thread pool and rank 0 writes the index from
// the rows the others send. DIR must then be on a file system every rank sees.
#pragma once

#include <string>
#include <vector>

#include "app/sweep/definition.h"

namespace app {

struct SweepOptions {
  std::string out_dir;
  int jobs = 0;         // threads per process; 0 = hardware concurrency (divided among the
                        // MPI ranks on one machine)
  bool resume = false;  // skip completed members, resume interrupted ones from their checkpoints
  bool quiet = false;   // no progress display even on a terminal
  // SIGINT/SIGTERM (with StopSignals installed by the caller) stop the sweep: running members
  // checkpoint and stop, no new member starts.
  bool handle_signals = false;
  // Members whose scenes agree up to their first loading stage start from one shared
  // compression kept in DIR/compressions/ (app/run/compression_cache.h; docs/sweeps.md); their
  // results are those of each member run alone. false: every member compresses its own sample.
  bool share_compressions = true;
};

// index.csv columns after `id` and the axis keys (one column per axis, named by its key path).
// clang-format off
inline constexpr const char* kSweepIndexColumns[] = {
    "replica", "seed", "status", "M_R", "M_R_stderr", "zeta", "zeta_stderr", "strain_rate",
    "strain_rate_stderr", "B_L", "B_U", "A_H_fit", "regime", "wall_time_s",
    "solid_fraction_start", "decay_exponent", "decay_exponent_stderr", "hysteresis_warning"};
// clang-format on

struct SweepMemberResult {
  std::string id;
  std::string dir;     // DIR/members/<id>
  std::string status;  // "done", "failed: <one-line reason>" (or "pending" on an MPI rank > 0)
  bool done() const { return status == "done"; }
  bool failed() const { return status.rfind("failed", 0) == 0; }
};

struct SweepResult {
  std::string index_path;                  // DIR/index.csv
  std::vector<SweepMemberResult> members;  // in definition order
  std::vector<std::string> failed;         // ids of the failed members
  bool is_root = true;  // false on MPI ranks other than 0 (which hold only their own members)
  int ranks = 1;
  // The signal (SIGINT, SIGTERM) that stopped the sweep, or 0: the running members wrote a
  // checkpoint and are `interrupted`, the others were not started; --resume continues.
  int signal = 0;
};

// Runs every member of the sweep. Throws app::CommandError when DIR holds another sweep (or any
// sweep without `resume`) and on I/O failures; member failures are reported in the result.
SweepResult RunSweep(const SweepDef& def, const SweepOptions& options);

// `ratchet sweep SWEEP_FILE`: reads the sweep, runs it (RunSweep) and reports as the command
// does. Throws CommandError when a signal stopped it (exit status 128 + the signal; the message
// says how to resume) or when a member failed (one line per failed member in the details);
// prints "wrote DIR: ..." on rank 0 unless opt.quiet. StopSignals are the caller's.
void RunSweepFile(const std::string& sweep_file, const SweepOptions& opt);

// Whether this build can spread a sweep over MPI ranks.
bool SweepMpiEnabled();

}  // namespace app
