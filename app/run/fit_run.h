// The hysteresis fit as a job (paper Sec. V, Eqs. 16-20; docs/calibration.md): `ratchet fit`
// on a run directory or a loops CSV, and the fit `ratchet simulate` makes of its own run.
//
// Both write, beside the input, the hysteresis block as YAML (hysteresis.yaml, or FILE), the
// per-cycle table (stem + "_cycles.csv") and the loop in scaled variables with both fitted
// branches (stem + "_loop.png", Fig. 8); for a run directory the block also goes into the
// `hysteresis:` key of summary.yaml.
#pragma once

#include <string>

namespace app {

// What `ratchet fit` was asked (its options, docs/design.md §9 and docs/calibration.md). Zero
// means "not given" for the numbers.
struct FitArgs {
  std::string input, out, centre = "eq16";
  double p0 = 0.0, dsigma = 0.0;
  int first_cycle = 0, last_cycle = 0;
  bool force = false, quiet = false;
};

// `ratchet fit`: fits the loops of a run directory or a loops CSV and writes the hysteresis
// YAML, the per-cycle table, the Fig. 8 plot and, for a run directory, its summary.yaml's
// hysteresis block (atomically; nothing is written over an input). Throws rio::InputError /
// CommandError (a refused fit) on failure.
void RunFit(const FitArgs& args);

// The fit of a run just finished, with `ratchet fit DIR`'s defaults (the steady window and
// loading.dsigma of the summary): `summary_text` is the summary.yaml the run is about to write,
// and the result is that text with its hysteresis block filled in, or, when the run is too short
// or too noisy for the fit, {fitted: false, reason} and a warning (`*failure` says why). The
// caller writes summary.yaml once.
std::string FitOwnRun(const std::string& run_dir, const std::string& summary_text,
                      std::string* failure);

}  // namespace app
