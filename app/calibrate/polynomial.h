// `ratchet calibrate --model poisson-poly|mr-poly`: zeta(dsigma) or M_R(dsigma) as the
// quadratic a + b dsigma + c dsigma^2 (paper Sec. VII.B, Fig. 13; calib::FitQuadratic), in
// linear space unless --space log. In units of P0 unless --units names a physical unit (run
// directories: dsigma P0 and M_R P0 converted; tables, columns dsigma and zeta or M_R, are
// taken as given).
#pragma once

#include "app/calibrate/fitted.h"
#include "app/calibrate/options.h"

namespace app {

// `runs`: the inputs are run directories (else table CSVs).
Fitted FitPolynomial(const CalibrateOptions& a, bool runs);

}  // namespace app
