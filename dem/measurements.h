// dem/measurements.h
// Micromechanical measurements from the current contacts (computed, not written: I/O is the
// caller's). Compression positive (STYLE Part 2 §4d).
#pragma once

#include "dem/world.h"

namespace dem {

struct ContactStatistics {
  std::size_t pair_contacts = 0;  // touching disk-disk contacts
  std::size_t wall_contacts = 0;  // touching disk-wall contacts
  std::size_t sliding_pairs = 0;  // pair contacts at the Coulomb cap
  std::size_t sliding_walls = 0;
  double coordination = 0.0;      // Z = 2 pair_contacts / N (rattlers included)
  double sliding_fraction = 0.0;  // sliding / touching, pairs only (0 if none)
  double mean_mobilised = 0.0;    // mean |f_t^e| / (mu f_n^e) over touching pairs
};
ContactStatistics ComputeContactStatistics(const World& world);

// Love-Weber average stress [N/m] over an area [m^2]:
//   sigma = (1/A) sum_c l_c (x) f_c,  l_c = x_i - x_j (pairs), x_i - contact point (walls),
// f_c the force on i. sigma_xy and sigma_yx are both kept: their difference is an equilibrium
// diagnostic, not noise to be averaged away.
struct Stress2 {
  double xx = 0, xy = 0, yx = 0, yy = 0;
  double Pressure() const { return 0.5 * (xx + yy); }
};
Stress2 AverageStress(const World& world, double area, bool include_walls);

}  // namespace dem
