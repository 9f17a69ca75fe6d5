// Fit of the Rayleigh-like hysteresis branches (paper Sec. V, Eqs. 18-19; models/hysteresis.h)
// to cyclic loops, per cycle and over the steady window, with standard errors.
//
//   gamma*_L = q*/M_R + B_L (h^2 - q*^2)   on loading,   gamma*_U = q*/M_R - B_U (h^2 - q*^2)
//   on unloading, h = dsigma / 2, residuals gamma*_obs - gamma*_model in linear space.
//
// Two variants are always fitted and reported (docs/design.md §4):
//   shared   parameters {B_L, B_U, M_R}: one M_R for both branches, estimated
//   fixed    M_R held at Eq. 14 (dsigma / gamma_R; over a window dsigma / mean gamma_R), so only
//            {B_L, B_U} are estimated
// A_H three ways: A_H_fit = (B_L + B_U) dsigma^3 / 6 (exact integral of the fitted branches),
// A_H_paper_eq20 = 5 (B_L + B_U) dsigma^3 / 24 (the paper's printed Eq. 20), A_H_loop (numerical
// loop area of the samples, loop_series.h; over a window the mean of the cycles).
//
// Loop centre. Eq. 16 places the loop with two samples: gamma_0 + gamma_R / 2 from gamma at the
// start, the peak and the end of the cycle. With measurement noise those two samples carry noise
// that the branches cannot absorb (a constant offset of gamma*), which biases B_L up and B_U down
// by offset / (2 h^2 / 3). LoopCentre::kFitted adds one offset per cycle (parameter
// "centre_<label>", gamma* = Eq. 16 + offset) estimated with the branches; in noise-free loops it
// is 0 and both choices agree. The default is the paper's (kEq16), which is what the paper's
// B_L, B_U (0.04543, 0.05554 at dsigma = 0.14) mean; use kFitted for noisy laboratory records.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calibration/curve_fit.h"
#include "calibration/loop_series.h"

namespace calib {

enum class LoopCentre { kEq16, kFitted };
std::optional<LoopCentre> LoopCentreFromString(const std::string& s);  // "eq16", "fitted"
std::string ToString(LoopCentre c);

struct HysteresisOptions {
  double dsigma = 0.0;  // loading amplitude in units of P0; 0: inferred from the deviator
  // Steady window by cycle label, inclusive; nullopt: the second half of the complete cycles.
  std::optional<int> first_cycle, last_cycle;
  LoopCentre centre = LoopCentre::kEq16;
  CurveFitOptions fit;  // loss, force, solver (bounds and fixed parameters are set here)
};

// One fitted variant: parameters {B_L, B_U, M_R[, centre_<label>...]} in CurveFitResult.
struct HysteresisVariant {
  CurveFitResult fit;
  double B_L = 0.0, B_U = 0.0, M_R = 0.0;                    // M_R in units of P0
  double B_L_stderr = 0.0, B_U_stderr = 0.0, M_R_stderr = 0.0;  // M_R_stderr 0 when fixed
  double A_H_fit = 0.0;         // (B_L + B_U) dsigma^3 / 6
  double A_H_paper_eq20 = 0.0;  // 5 (B_L + B_U) dsigma^3 / 24
};

struct HysteresisCycle {
  ScaledLoop loop;
  HysteresisVariant shared;
  HysteresisVariant fixed_mr;
};

struct HysteresisResult {
  double dsigma = 0.0;
  bool dsigma_inferred = false;
  LoopCentre centre = LoopCentre::kEq16;
  std::vector<HysteresisCycle> cycles;  // every complete cycle, in order
  int first_cycle = 0, last_cycle = 0;  // steady window used (labels)
  int window_cycles = 0;                // cycles in the window
  HysteresisVariant shared;             // window fit, M_R free
  HysteresisVariant fixed_mr;           // window fit, M_R = dsigma / mean gamma_R
  double A_H_loop = 0.0;                // mean numerical loop area over the window
  double A_H_loop_stderr = 0.0;         // standard error of that mean (0 for one cycle)
  double M_R_eq14 = 0.0;                // dsigma / mean gamma_R over the window
  std::vector<std::string> warnings;    // cycles left out (no recovered strain), ...
};

// A cycle that recovers no strain on unloading (gamma_R <= 0: Eq. 14 and Eq. 16 undefined) is
// left out, with a warning. Throws std::invalid_argument when the series has no usable complete
// cycle, dsigma is not > 0 or the window holds no cycle. Fits the solver cannot complete are reported in the variants' `fit`.
HysteresisResult FitHysteresis(const LoopSeries& series, const HysteresisOptions& options);

}  // namespace calib
