// What is measured per loading cycle (paper Secs. IV-V; DESIGN §3) and the steady-state
// analysis of the per-cycle table.
//
// Strains are compression-positive, eps_i = (L0_i - L_i) / L0_i, L0 the box lengths at the start
// of cyclic loading; gamma = eps_2 - eps_1 (Eq. 13). Stresses in units of P0.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "dem/lab/biaxial_def.h"

namespace lab {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

struct Estimate {
  double value = kNaN;
  double stderr_ = kNaN;
};

enum class Regime { kShakedown, kRatcheting, kCollapse, kUndetermined };
std::string ToString(Regime r);

struct SteadyState {
  bool found = false;
  int first_cycle = 0;  // first and last cycle of the steady window (1-based, inclusive)
  int last_cycle = 0;
  Estimate strain_rate;  // slope of gamma_p against N over the window [1/cycle], OLS stderr
  Estimate M_R;          // mean over the window, standard error of the mean [P0]
  Estimate zeta;
  Estimate A_H_loop;
  Regime regime = Regime::kUndetermined;
  std::string note;  // why the regime was chosen, or why no window was found
};

// Finds the post-compaction transient and the steady window of a cyclic stage, and classifies
// the regime (DESIGN §3):
//  - the increments d_N = gamma_p(N) - gamma_p(N-1) of the last third of the cycles set the
//    reference level; the window starts at the first cycle from which a running mean of d_N
//    stays within two standard errors of that level;
//  - undetermined: the rate is significantly negative (the strain still going back);
//  - shakedown: the steady rate is below analysis.shakedown_rate, or not two standard errors
//    above zero; collapse: the rate over the second half of the window exceeds that of the
//    first half by more than four combined standard errors and 50 %; ratcheting otherwise.
SteadyState AnalyseSteadyState(const std::vector<CycleRecord>& cycles, const AnalysisDef& def);

// Ordinary least squares y = a + b x; returns b and its standard error (NaN if under 3 points).
Estimate LinearSlope(const std::vector<double>& x, const std::vector<double>& y);
// Mean and standard error of the mean.
Estimate MeanWithError(const std::vector<double>& v);

}  // namespace lab
