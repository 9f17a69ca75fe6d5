// ratchet fit INPUT [--out FILE] [--p0 P0]   (docs/design.md §9; docs/calibration.md): the
// flags of `ratchet fit`; the work is RunFit (app/run/fit_run.cc).
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/flag_number.h"
#include "app/run/fit_run.h"

namespace app {

void RegisterFit(CLI::App& cli) {
  auto* cmd = cli.add_subcommand(
      "fit", "Fit the hysteresis branches (Eqs. 18-19) to the loops of a run directory or CSV");
  auto args = std::make_shared<FitArgs>();
  cmd->add_option("input", args->input,
                  "run directory (timeseries.csv + summary.yaml) or loops CSV with columns t, "
                  "sigma1, sigma2, eps1, eps2 (or sigma3, sigma_d; optional cycle)")
      ->required();
  cmd->add_option("--out", args->out,
                  "hysteresis YAML to write (default: DIR/hysteresis.yaml, or "
                  "LOOPS_hysteresis.yaml beside a CSV)");
  cmd->add_option("--p0", args->p0,
                  "confining pressure of a CSV in physical stress units (stresses are divided "
                  "by it); without it the CSV is in units of P0")
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--dsigma", args->dsigma,
                  "loading amplitude in units of P0 (default: loading.dsigma of summary.yaml, "
                  "else inferred from the deviator)")
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--first-cycle", args->first_cycle, "first cycle of the steady window")
      ->check(FlagNumber<int>(rio::Range::AtLeast(1)));
  cmd->add_option("--last-cycle", args->last_cycle, "last cycle of the steady window")
      ->check(FlagNumber<int>(rio::Range::AtLeast(1)));
  cmd->add_option("--centre", args->centre,
                  "loop centre: eq16 (gamma_0 + gamma_R/2, the paper) or fitted (one offset "
                  "per cycle, for noisy records)")
      ->check(CLI::IsMember({"eq16", "fitted"}));
  cmd->add_flag("--force", args->force, "write a fit the identifiability guard refuses, with a warning");
  cmd->add_flag("--quiet", args->quiet, "no report on stdout");
  cmd->callback([args]() { RunFit(*args); });
}

}  // namespace app
