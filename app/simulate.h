// `ratchet simulate`: one virtual-lab run into a run directory (DESIGN §8), with progress,
// checkpoints and --resume. The logic lives here (in ratchet_app) so tests can drive it.
#pragma once

#include <string>

#include "dem/lab/biaxial_def.h"

namespace app {

struct SimulateOptions {
  std::string out_dir;
  bool resume = false;       // continue from DIR/checkpoint.bin if there is one
  bool quiet = false;        // no progress even on a terminal
  // Stop (as a kill would) after this many checkpoints have been written; 0 = never. For tests
  // of --resume; not a user option.
  int stop_after_checkpoints = 0;
};

struct SimulateOutcome {
  bool completed = false;  // false when stopped (stop_after_checkpoints)
  bool already_done = false;  // --resume found a finished run
  std::string summary_path;
};

// Runs the scene and writes the run directory. Throws rio::InputError / app::CommandError /
// lab::RunError on failure, leaving the last checkpoint in place.
SimulateOutcome Simulate(const lab::BiaxialDef& def, const SimulateOptions& options);

}  // namespace app
