// ratchet sweep SWEEP.yaml --out DIR [--jobs K] [--resume] [--quiet]   (DESIGN §9; also under
// mpirun when built with RATCHET_MPI)
#include <iostream>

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
    std::string sweep, out;
    int jobs = 0;
    bool resume = false, quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("sweep", args->sweep, "sweep file (docs/sweeps.md)")->required();
  cmd->add_option("--out", args->out, "sweep directory to write: index.csv, members/<id>/")
      ->required();
  cmd->add_option("--jobs,-j",
                  args->jobs,
                  "members run at once by each process (default: the cores, shared among the "
                  "MPI ranks of one machine)")
      ->check(FlagNumber<int>(rio::Range::AtLeast(0)));
  cmd->add_flag("--resume",
                args->resume,
                "skip completed members and resume interrupted ones from their checkpoints");
  cmd->add_flag("--quiet", args->quiet, "no progress display");
  cmd->callback([args]() {
    const SweepDef def = ReadSweep(args->sweep);
    SweepOptions opt;
    opt.out_dir = args->out;
    opt.jobs = args->jobs;
    opt.resume = args->resume;
    opt.quiet = args->quiet;
    opt.handle_signals = true;
    const StopSignals signals;  // once for every member (each checkpoints and stops)
    const SweepResult r = RunSweep(def, opt);
    if (!r.is_root) return;  // rank 0 reports for the whole sweep
    if (r.signal != 0) {
      throw CommandError(args->out + ": sweep interrupted by " + std::string(SignalName(r.signal)) +
                             "; the running members wrote checkpoints (" + r.index_path + ")",
                         "resume with: ratchet sweep " + args->sweep + " --out " + args->out +
                             " --resume",
                         128 + r.signal);
    }
    if (!r.failed.empty()) {
      std::string details;
      for (const SweepMemberResult& m : r.members) {
        if (m.failed()) details += (details.empty() ? "" : "\n") + m.id + ": " + m.status;
      }
      std::string ids;
      for (const std::string& id : r.failed) ids += (ids.empty() ? "" : ", ") + id;
      throw CommandError(std::to_string(r.failed.size()) + " of " +
                             std::to_string(r.members.size()) + " sweep members failed (" + ids +
                             "); see " + r.index_path,
                         details);
    }
    if (!args->quiet) {
      std::cout << "wrote " << args->out << ": " << r.members.size()
                << " members done (index: " << r.index_path << ")\n";
    }
  });
}

}  // namespace app
