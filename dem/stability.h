// dem/stability.h
// Time scales and time-step limits.
//
// * t_s = sqrt(m_bar / k_n), m_bar the mass of a disk of mean radius (docs/design.md §1: the paper's
//   "t_s = sqrt(k_n / rho lambda^2)" is dimensionally a frequency; we use its inverse in the
//   form of a time). Express dt, t0 and 1/gamma in units of t_s.
// * Contact time of a linear spring-dashpot: contact_model.h LinearContactTime.
// * Stability: on x'' = -omega^2 x, velocity Verlet is stable for omega dt < 2; Gear-5 with
//   c0 = 3/16 for omega dt < ~0.31 (measured: energy bounded over 1e5 steps at 0.30, growing at
//   0.32; tests/dem/stability_test.cc re-measures it). With c0 = 3/20 the undamped oscillator
//   grows slowly at every omega dt (1.4e-4 in energy per 1e5 steps at omega dt = 0.1), which is
//   why 3/16 is the default (docs/engine.md).
//   The stiffest mode is estimated from the current contacts: for each contact
//     normal:      omega^2 = k_tan (1/m_i + 1/m_j),  k_tan the law's Stiffness (contact_law.h):
//                  k_n (Hooke), k_n 2h / L_c (area law: dA/d delta = 2h, the chord length,
//                  grows like sqrt(delta)), k_n for walls (Eq. 9);
//     tangential:  omega^2 = k_t (1/m_i + 1/m_j + l_i^2/I_i + l_j^2/I_j)   (rotation included);
//   and, as a network bound, Gershgorin on M^-1/2 K M^-1/2 (translational):
//     omega^2 <= max_i sum_{c at i} k_c (1/m_i + 1/sqrt(m_i m_j)).
#pragma once

#include "dem/integrator.h"

namespace dem {

class World;

inline constexpr double kVerletCriticalOmegaDt = 2.0;
inline constexpr double kGear5CriticalOmegaDt = 0.30;  // c0 = 3/16, measured (see above)

double CharacteristicTime(double mean_mass, double normal_stiffness);  // t_s [s]
double CriticalOmegaDt(IntegratorType type);

struct StabilityEstimate {
  double omega_contact = 0.0;  // largest single-contact angular frequency [1/s]
  double omega_network = 0.0;  // Gershgorin bound over the contact network [1/s]
  double max_stiffness = 0.0;  // largest tangent normal stiffness of a current contact [N/m]
  double dt_limit = 0.0;       // CriticalOmegaDt / omega_network [s] (inf without contacts)
  bool stable = true;          // dt_limit > world time step
};

// From the current contacts of a world (overlaps as they are now).
StabilityEstimate EstimateStability(const World& world);

// For a scene before it is built: a disk of mass m_min [kg] between two others with tangent
// stiffness k_max [N/m] each: omega = sqrt(4 k_max / m_min) (two contacts, fixed neighbours).
double StableTimeStepBound(IntegratorType type, double max_stiffness, double min_mass);

}  // namespace dem
