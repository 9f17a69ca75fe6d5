// ratchet demo [--out DIR] [--sweep FILE] [--jobs K] [--quiet]   (docs/design.md §9; issue 6
// "the main job"). The work is app/study/demo.h: runs, fits, calibration, export, plot, report on
// the built-in sweep (data/sweeps/demo.yaml) or a user's.
#include "app/cli/commands.h"
#include "app/cli/flag_number.h"
#include "app/cli/registry.h"
#include "app/study/demo.h"

namespace app {

const char* DemoSweepYaml();  // generated from data/sweeps/demo.yaml

void RegisterDemo(CLI::App& cli) {
  auto* cmd = cli.add_subcommand(
      "demo", "The main job on the built-in sweep: runs, fits, calibration, export, report");
  auto a = std::make_shared<DemoOptions>();
  cmd->add_option("--out", a->out, "output directory (default: demo-out)");
  cmd->add_option("--jobs", a->jobs, "parallel runs (default: all cores)")
      ->check(FlagNumber<int>(rio::Range::AtLeast(0)));
  cmd->add_option("--sweep", a->sweep_file,
                  "run this sweep instead of the built-in data/sweeps/demo.yaml (same two axes, "
                  "base: default)");
  cmd->add_flag("--quiet", a->quiet, "only the report");
  cmd->callback([a]() {
    a->builtin_sweep = DemoSweepYaml();
    RunDemo(*a, RunCommand);
  });
}

}  // namespace app
