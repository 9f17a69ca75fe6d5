// Cyclic stress-strain time series: splitting into cycles, loading and unloading branches, the
// scaled variables of the paper's Sec. V, and the numerical loop area.
//
// Conventions (docs/design.md §2): stresses in units of the confining pressure P0, strains compression
// positive, gamma = eps2 - eps1 (Eq. 13). The deviator d = sigma2 - sigma1 goes 0 -> dsigma -> 0
// in each cycle (Eq. 11: sigma2 = P0 {1 + (dsigma/2)[1 - cos(2 pi t / t0)]}).
//
// Cycles. When the series has a usable cycle column (a run's `cycle`: whole numbers that never
// decrease, 0 before cycling), the lab's own boundaries are used: cycle k runs from where label
// k begins to where it ends (at each change of label, the smaller-deviator of the two samples
// that meet), its peak the largest deviator in it, so a first cycle that overshoots cannot hide
// the others; a last cycle that has not unloaded (final deviator above the middle of the range)
// is incomplete and dropped. Otherwise cycles are found from the
// deviator alone, so that laboratory records without a cycle column work too: a cycle is the
// stretch between two consecutive deviator minima ("troughs", d within
// 5 % of the range of its minimum) that contains one excursion above 75 % of the range (the
// peak). A first or last cycle that does not start or end in a trough is incomplete and dropped.
// Per cycle (Secs. III-IV):
//   gamma_0  = gamma at the start of the cycle (permanent strain up to the end of the previous one)
//   gamma_R  = gamma(peak) - gamma(end)  recovered on unloading (docs/design.md §3)
//   M_R      = dsigma / gamma_R                                              (Eq. 14)
//   gamma*   = gamma_0 + gamma_R / 2 - gamma                                 (Eq. 16)
//   q*       = dsigma / 2 - (sigma2 - sigma1)                                (Eq. 17)
//   loading  = samples from the start to the peak, unloading = after the peak to the end
//   A_H_loop = closed integral of (sigma2 - sigma1) d gamma over the cycle's samples (trapezoid).
//              The deviator is 0 at both ends, so the value does not depend on whether the strain
//              loop closes (integration by parts: int d dgamma = -int gamma dd). Positive for the
//              clockwise loops of Fig. 1 (loading branch left of the unloading branch).
#pragma once

#include <string>
#include <vector>

namespace calib {

struct LoopSeries {
  std::vector<double> t;       // time, any unit (only its order matters)
  std::vector<double> sigma1;  // lateral stress, units of P0
  std::vector<double> sigma2;  // axial (cycled) stress, units of P0
  std::vector<double> eps1;    // lateral strain, compression positive
  std::vector<double> eps2;    // axial strain, compression positive
  std::vector<double> cycle;   // optional cycle number per sample (a run's `cycle` column)
};

// Sample indices of one complete cycle; `begin` and `end` are troughs, `peak` the maximum deviator.
struct Cycle {
  int label = 0;  // the `cycle` column at the peak, else 1, 2, ... in order
  std::size_t begin = 0, peak = 0, end = 0;
};

// Complete cycles in time order. Throws std::invalid_argument (with the reason) when the columns
// differ in length, a value is not finite, or no complete cycle is found.
std::vector<Cycle> SplitCycles(const LoopSeries& series);

// The median over cycles of max - min of the deviator: the amplitude dsigma when it is not given.
double InferDeviatorAmplitude(const LoopSeries& series, const std::vector<Cycle>& cycles);

// One cycle in the scaled variables of Eqs. 16-17.
struct ScaledLoop {
  int label = 0;
  double dsigma = 0.0;    // amplitude used for q* (units of P0)
  double gamma_0 = 0.0;   // Eq. 16
  double gamma_R = 0.0;   // recovered strain
  double M_R_eq14 = 0.0;  // dsigma / gamma_R (units of P0)
  double A_H_loop = 0.0;  // numerical loop area (units of P0)
  std::vector<double> q_loading, gamma_star_loading;      // Eq. 17, Eq. 16 on loading
  std::vector<double> q_unloading, gamma_star_unloading;  // ... on unloading
};

ScaledLoop ScaleCycle(const LoopSeries& series, const Cycle& cycle, double dsigma);

// Closed integral of (sigma2 - sigma1) d gamma over samples [begin, end] (trapezoid rule).
double LoopArea(const LoopSeries& series, std::size_t begin, std::size_t end);

}  // namespace calib
