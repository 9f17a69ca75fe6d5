// `ratchet calibrate --model strain-rate`: the permanent strain rate of the ratcheting regime
// as the power law of paper Eq. 27,
//     dgamma/dN = C (P0/k_n)^exp_p0 dsigma^exp_dsigma mu^exp_mu (k_t/k_n)^exp_kt
// with free exponents (calib::FitStrainRateLaw), or the single-factor law (Eqs. 21-23,
// Fig. 9b) when only one factor varies; in log space unless --space linear.
//
// Run directories: only a steady rate belongs in the law (docs/scenes.md): a run whose regime
// is not in RateRegimes (ratcheting and --include-regimes) or whose rate is not > 0 is left out
// with one line on stderr, never a refusal of the whole set. Tables: columns P0_over_kn,
// dsigma, mu, kt_over_kn, strain_rate (every cell > 0).
#pragma once

#include "app/calibrate/fitted.h"
#include "app/calibrate/options.h"

namespace app {

// `runs`: the inputs are run directories (else table CSVs).
Fitted FitStrainRate(const CalibrateOptions& a, bool runs);

}  // namespace app
