// What is measured per loading cycle (paper Secs. IV-V; docs/design.md §3) and the steady-state
// analysis of the per-cycle table.
//
// Strains are compression-positive, eps_i = (L0_i - L_i) / L0_i, L0 the box lengths at the start
// of cyclic loading; gamma = eps_2 - eps_1 (Eq. 13). Stresses in units of P0.
#pragma once

#include <string>
#include <vector>

#include "dem/biaxial/definition.h"
#include "dem/biaxial/estimate.h"
#include "dem/biaxial/rate_trend.h"

namespace biaxial {

struct CycleRecord {
  int stage = 0;             // index of the cyclic stage in BiaxialDef::stages
  int cycle = 0;             // 1-based within the cyclic stage
  double t_end = 0;          // time at the end of the cycle [t_s], counted from the stage start
  double gamma_p = kNaN;     // permanent deviatoric strain at the end of the cycle
  double eps1_R = kNaN;      // resilient strains recovered from the (measured) peak of sigma_2
                             // to the end of the cycle
  double eps2_R = kNaN;
  double gamma_R = kNaN;     // eps2_R - eps1_R
  double M_R = kNaN;         // Delta sigma / gamma_R (Eq. 14) [P0]
  double zeta = kNaN;        // -eps1_R / eps2_R (Eq. 15)
  double A_H_loop = kNaN;    // closed integral of (sigma_2 - sigma_1)/P0 d gamma over the cycle
  // Energies of the cycle [J] (per disk thickness as given), and the dimensionless dissipation
  // D / (P0 A) with A the sample area, comparable with A_H (paper Sec. V).
  double dissipated_energy = kNaN;     // (friction + viscous) / (P0 A)
  double dissipated_friction = kNaN;   // [J]
  double dissipated_viscous = kNaN;    // [J]
  double boundary_work = kNaN;         // work of the walls on the grains [J]
  double stored_energy_change = kNaN;  // change of kinetic + elastic energy [J]
  double energy_balance_error = kNaN;  // (W - dE - D) / max(|W|, D), relative
  double sliding_fraction = kNaN;      // mean over the cycle of the sliding fraction
  double coordination = kNaN;          // at the end of the cycle
  double solid_fraction = kNaN;        // at the end of the cycle
  double sigma1_error = kNaN;          // max over the cycle of |sigma_1 / P0 - 1|
  double sigma1_rms_error = kNaN;      // root mean square over the cycle of sigma_1 / P0 - 1
};

// Resilient response of one cycle from the strains at the peak of sigma_2 and at the end of the
// cycle (Eqs. 13-15): eps_i^R = eps_i(peak) - eps_i(end).
void FillResilient(double eps1_peak,
                   double eps2_peak,
                   double eps1_end,
                   double eps2_end,
                   double dsigma,
                   CycleRecord* record);

// The regimes of the paper (Sec. IV, Fig. 5) as the analysis decides them (docs/scenes.md):
// shakedown (no significant accumulation), ratcheting (a constant rate), decaying (a rate still
// falling: post-compaction not over, no steady rate to report), collapse (a growing rate), and
// undetermined (the run cannot tell, with the reason in the note).
enum class Regime { kShakedown, kRatcheting, kDecaying, kCollapse, kUndetermined };
std::string ToString(Regime r);

struct SteadyState {
  bool found = false;
  // The steady window of the resilient quantities: the post-compaction transient excluded
  // (1-based cycles, inclusive).
  int first_cycle = 0;
  int last_cycle = 0;
  Estimate M_R;          // mean over the window, standard error of the mean [P0]
  Estimate zeta;
  Estimate A_H_loop;
  // The rate window: the last third of the cycles (at least analysis.min_steady_cycles).
  int rate_first_cycle = 0;
  int rate_last_cycle = 0;
  Estimate strain_rate;  // slope of gamma_p against N over the rate window [1/cycle], OLS stderr
  RateTrend trend;       // decay exponent of the increments over the last two thirds (rate_trend.h)
  Regime regime = Regime::kUndetermined;
  std::string note;  // why the regime was chosen, or why no window was found
};

// Analyses the per-cycle table of one cyclic stage (docs/scenes.md, "Steady state and regime"):
//  - the steady window (M_R, zeta, A_H_loop): it starts at the first cycle from which a running
//    mean of the increments d_N stays within two standard errors of their level over the last
//    third of the cycles, and runs to the end;
//  - the strain rate: the least-squares slope of gamma_p over the last third of the cycles;
//  - the trend: the decay exponent alpha of d_N ~ N^-alpha over the last two thirds
//    (rate_trend.h), with its standard error s;
//  - the regime, tested in this order (t = analysis.max_decay_exponent; a rate is significant
//    when it is above analysis.shakedown_rate and two standard errors above zero):
//    collapse when the rate is significant and alpha + 2 s < -t (growing);
//    undetermined when M_R is not positive (no elastic response: the sample was not loaded as
//    intended) or the rate is significantly negative (the strain still going back);
//    shakedown when the rate is not significant;
//    decaying when alpha - 2 s > t (still falling: post-compaction not over);
//    ratcheting when [alpha - 2 s, alpha + 2 s] lies within [-t, t] (a constant rate);
//    undetermined otherwise (the trend is not resolved: more cycles are needed).
SteadyState AnalyseSteadyState(const std::vector<CycleRecord>& cycles, const AnalysisDef& def);

// The regime tests above alone, on a steady state already measured (its strain_rate, trend and
// M_R; the windows only name cycles in `why`): what AnalyseSteadyState decides for those numbers
// under `def`'s shakedown_rate and max_decay_exponent. `ratchet calibrate --shakedown-rate`
// re-derives a finished run's regime with it from its summary.yaml.
Regime ClassifyRegime(const SteadyState& s, const AnalysisDef& def, std::string* why);

}  // namespace biaxial
