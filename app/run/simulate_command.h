// `ratchet simulate SCENE --out DIR` as a command (docs/design.md §9): the run, then what the
// user is told. A run stopped by a signal fails with 128 + N and the command that resumes it; a
// finished run with results it could not measure fails with kExitIncomplete, naming them.
#pragma once

#include <functional>
#include <string>

#include "app/run/simulate.h"
#include "dem/biaxial/definition.h"

namespace app {

struct SimulateCommand {
  std::string scene;  // as given: a file, or "default" for the built-in scene
  std::string out;
  bool resume = false, quiet = false;
};

// Runs `scene` into c.out and reports. `on_finished` runs once the run is complete (before the
// incomplete-results check), e.g. to write files beside it.
void RunSimulateCommand(const biaxial::BiaxialDef& scene, const SimulateCommand& c,
                        const std::function<void()>& on_finished = {});

}  // namespace app
