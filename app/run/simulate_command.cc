#include "app/run/simulate_command.h"

#include <iostream>

#include "app/io/command_error.h"
#include "app/run/stop_signals.h"

namespace app {

void RunSimulateCommand(const biaxial::BiaxialDef& scene, const SimulateCommand& c,
                        const std::function<void()>& on_finished) {
  SimulateOptions opt;
  opt.out_dir = c.out;
  opt.resume = c.resume;
  opt.quiet = c.quiet;
  opt.handle_signals = true;
  const SimulateOutcome r = Simulate(scene, opt);
  if (r.signal != 0) {
    throw CommandError(
        c.out + ": interrupted by " + SignalName(r.signal) + "; a checkpoint was written",
        "resume with: ratchet simulate " + c.scene + " --out " + c.out + " --resume",
        128 + r.signal);
  }
  if (on_finished) on_finished();
  if (r.already_done) {
    std::cout << c.out << ": the run is complete already (" << r.summary_path << ")\n";
  } else if (!c.quiet) {
    std::cout << "wrote " << c.out << " (summary: " << r.summary_path << ")\n";
  }
  if (!r.unmeasured.empty()) {
    std::string details;
    for (const std::string& u : r.unmeasured) details += (details.empty() ? "" : "\n") + u;
    throw CommandError(c.out + ": the run is incomplete: " + std::to_string(r.unmeasured.size()) +
                           " result(s) could not be measured (null in " + r.summary_path +
                           ", with the reason)",
                       details, kExitIncomplete);
  }
}

}  // namespace app
