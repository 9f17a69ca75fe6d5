// `ratchet calibrate --model run-law --result R --factor F [--factor-range MIN,MAX]`: a run
// result as a power law of a scene factor over run directories, result = C factor^exponent
// (app/calibrate/run_laws.h; the paper's Figs. 7-15), written as catalogue form
// "<result>-vs-<factor>" with coefficients C and exponent. Runs left out are listed on stderr.
#pragma once

#include "app/calibrate/fitted.h"
#include "app/calibrate/options.h"

namespace app {

// `runs`: the inputs are run directories; tables are refused (CommandError).
Fitted FitRunLawModel(const CalibrateOptions& a, bool runs);

}  // namespace app
