// ratchet calibrate INPUT... --model MODEL [--space log|linear] [--units kPa|MPa|psi] [--force]
//                   --out FILE                        (docs/design.md §9; docs/calibration.md)
//
// Parses the flags; the job is app/calibrate/calibrate.h.
#include <memory>

#include "app/calibrate/calibrate.h"
#include "app/calibrate/run_laws.h"
#include "app/cli/commands.h"
#include "app/cli/flag_number.h"

namespace app {

void RegisterCalibrate(CLI::App& cli) {
  auto* cmd = cli.add_subcommand(
      "calibrate", "Fit a resilient or permanent model to tables or run directories");
  auto a = std::make_shared<CalibrateOptions>();
  std::string models;
  for (const std::string& m : CalibrateModelNames()) models += (models.empty() ? "" : ", ") + m;
  cmd->add_option("inputs", a->inputs,
                  "table CSVs (sigma3, sigma_d, M_R [, theta, tau_oct]; or the model's columns, "
                  "docs/calibration.md) or run directories")
      ->required();
  cmd->add_option("--model", a->model, "one of: " + models)
      ->required()
      ->check(CLI::IsMember(CalibrateModelNames()));
  cmd->add_option("--space", a->space, "residual space (default: log, linear for polynomials)")
      ->check(CLI::IsMember({"log", "linear"}));
  cmd->add_option("--units", a->units,
                  "stress unit of table columns without a unit in their header (sigma3 [kPa]) and "
                  "of the result: kPa, MPa, psi (no default: an unlabelled table needs it); for "
                  "run directories, converts from loading.stress_unit; P0 for polynomials in "
                  "units of the confining pressure");
  cmd->add_option("--delimiter", a->delimiter,
                  "column separator of table CSVs: ',' (default), ';' or tab");
  cmd->add_option("--decimal", a->decimal, "decimal mark of table CSVs: '.' (default) or ','");
  cmd->add_option("--loss", a->loss, "robust loss: none, huber, cauchy")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}));
  cmd->add_option("--loss-scale", a->loss_scale, "scale of the robust loss, in residual units")
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--name", a->name, "material name (default: the first input's name)");
  cmd->add_option("--out", a->out, "material file to write (an existing one gets this model "
                                   "added or replaced)")
      ->required();
  cmd->add_option("--include-regimes", a->include_regimes,
                  "strain-rate, run-law: regimes whose strain rate counts besides ratcheting "
                  "(decaying, undetermined, shakedown, collapse; docs/scenes.md)")
      ->delimiter(',')
      ->check(CLI::IsMember({"ratcheting", "decaying", "undetermined", "shakedown", "collapse"}));
  cmd->add_flag("--pool-trend", a->pool_trend,
                "run-law, strain rate: runs whose own trend is unresolved count when the runs "
                "together show a steady rate (the group trend test, docs/calibration.md)");
  cmd->add_option("--shakedown-rate", a->shakedown_rate,
                  "run-law, strain rate: re-derive every run's regime from its summary with this "
                  "analysis.shakedown_rate [1/cycle] (0: shakedown only when the rate is not two "
                  "standard errors above zero, the paper's definition; docs/calibration.md)")
      ->check(FlagNumber<double>(rio::Range::AtLeast(0.0)));
  std::string results, factors;
  for (const std::string& r : RunResultNames()) results += (results.empty() ? "" : ", ") + r;
  for (const std::string& x : RunFactorNames()) factors += (factors.empty() ? "" : ", ") + x;
  cmd->add_option("--result", a->result, "run-law: the run result, one of: " + results)
      ->check(CLI::IsMember(RunResultNames()));
  cmd->add_option("--factor", a->factor, "run-law: the factor, one of: " + factors)
      ->check(CLI::IsMember(RunFactorNames()));
  cmd->add_option("--factor-range", a->factor_range,
                  "run-law: only runs with the factor in MIN,MAX (e.g. Fig. 15: 0,0.1)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_flag("--force", a->force,
                "write a fit the identifiability guard refuses, with the reason in warnings");
  cmd->add_flag("--quiet", a->quiet, "no report on stdout");
  cmd->callback([a]() { Calibrate(*a); });
}

}  // namespace app
