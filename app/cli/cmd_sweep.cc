// ratchet sweep SWEEP.yaml --out DIR [--jobs K] [--resume] [--quiet]   (docs/design.md §9; also
// under mpirun when built with RATCHET_MPI). The work is RunSweepFile (app/sweep/sweep.h).
#include "app/cli/commands.h"
#include "app/cli/flag_number.h"
#include "app/run/stop_signals.h"
#include "app/sweep/sweep.h"

namespace app {

void RegisterSweep(CLI::App& cli) {
  auto* cmd = cli.add_subcommand(
      "sweep",
      "Run a parameter sweep of virtual biaxial tests (sweep YAML, docs/sweeps.md) in "
      "parallel; also under mpirun");
  struct Args {
    std::string sweep;
    SweepOptions opt;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("sweep", args->sweep, "sweep file (docs/sweeps.md)")->required();
  cmd->add_option("--out", args->opt.out_dir, "sweep directory to write: index.csv, members/<id>/")
      ->required();
  cmd->add_option("--jobs,-j",
                  args->opt.jobs,
                  "members run at once by each process (default: the cores, shared among the "
                  "MPI ranks of one machine)")
      ->check(FlagNumber<int>(rio::Range::AtLeast(0)));
  cmd->add_flag("--resume",
                args->opt.resume,
                "skip completed members and resume interrupted ones from their checkpoints");
  cmd->add_flag("--quiet", args->opt.quiet, "no progress display");
  cmd->callback([args]() {
    SweepOptions opt = args->opt;
    opt.handle_signals = true;
    const StopSignals signals;  // once for every member (each checkpoints and stops)
    RunSweepFile(args->sweep, opt);
  });
}

}  // namespace app
