// `ratchet calibrate --model k-theta|uzan|uzan-equal|mepdg|nchrp-1-28a|witczak-uzan`: a
// resilient-modulus model M_R(sigma3, sigma_d) (models/resilient.h) fitted by
// calib::FitResilientModel, in log space unless --space linear (docs/calibration.md).
//
// Tables: columns sigma3, sigma_d, M_R [, theta, tau_oct] in the unit of their headers or
// --units; tables in different units are converted exactly into the first one's (one line on
// stderr each). Run directories: the 2D -> triaxial mapping of RunResilientPoint
// (app/calibrate/fit_tables.h; theta is the 2D trace, paper Eq. 25), in loading.stress_unit
// or --units. The normalising stress is p_a = 101.325 kPa in the data's unit.
#pragma once

#include "app/calibrate/fitted.h"
#include "app/calibrate/options.h"

namespace app {

// `runs`: the inputs are run directories (else table CSVs).
Fitted FitResilient(const CalibrateOptions& a, bool runs);

}  // namespace app
