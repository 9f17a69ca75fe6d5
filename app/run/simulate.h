// `ratchet simulate`: one virtual-lab run into a run directory (docs/design.md §8), with progress,
// checkpoints and --resume. The logic lives here (in ratchet_app) so tests can drive it.
#pragma once

#include <string>
#include <vector>

#include "dem/biaxial/definition.h"

namespace app {

struct SimulateOptions {
  std::string out_dir;
  bool resume = false;       // continue from DIR/checkpoint.bin if there is one
  bool quiet = false;        // no progress even on a terminal
  // Stop (as a kill would) after this many checkpoints have been written; 0 = never. For tests
  // of --resume; not a user option.
  int stop_after_checkpoints = 0;
  // SIGINT/SIGTERM write a checkpoint at the next step boundary and stop the run
  // (SimulateOutcome::signal). Installs the handlers (StopSignals) unless they are installed
  // already, as `sweep` does once for all its members.
  bool handle_signals = false;
  // A directory of shared compressions (app/run/compression_cache.h), or "" for none: a fresh
  // run whose scene has a compression before its first loading stage starts from the packing
  // kept there under the key of its scene (computing it first when missing), and records that
  // in DIR/compression_cache.yaml. The results are those of the run done alone.
  std::string compression_cache;
  // Threads of the run when the scene says numerics.threads: auto; 0 = the default (one thread,
  // docs/engine.md "Threads"). A sweep passes 1 (its members run side by side). Results do not
  // depend on it.
  int auto_threads = 0;
};

struct SimulateOutcome {
  bool completed = false;  // false when stopped (stop_after_checkpoints)
  bool already_done = false;  // --resume found a finished run
  std::string summary_path;
  int signal = 0;  // the signal (SIGINT, SIGTERM) that stopped the run at a checkpoint, or 0
  // Results the run could not measure ("M_R: why"): summary.yaml has them as null with the
  // reason; the run is incomplete.
  std::vector<std::string> unmeasured;
};

// Runs the scene and writes the run directory, holding its lock (DirLock) throughout. Throws
// rio::InputError / app::CommandError / biaxial::RunError on failure, leaving the last checkpoint in
// place; a fresh run refused before its first checkpoint removes what it wrote (and the
// directory, when it created it).
SimulateOutcome Simulate(const biaxial::BiaxialDef& def, const SimulateOptions& options);

}  // namespace app
