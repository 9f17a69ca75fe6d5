// One row of the time series of a biaxial run (timeseries.csv, docs/design.md §8).
#pragma once

#include <string>
#include <vector>

namespace biaxial {

struct SampleRow {
  double t = 0;                 // time since the start of the run [t_s]
  int stage = 0;                // index into BiaxialDef::stages
  int cycle = 0;                // 1-based cycle of a cyclic stage (the one under way); 0 otherwise
  double sigma1 = 0;            // horizontal wall stress [P0]
  double sigma2 = 0;            // vertical wall stress [P0]
  double eps1 = 0;              // compression-positive strains since the start of cyclic loading
  double eps2 = 0;              // (0 before it: L0 is taken there)
  double gamma = 0;             // eps2 - eps1 (Eq. 13)
  double sliding_fraction = 0;  // contacts with |f_t| = mu f_n / all contacts
  double kinetic_energy = 0;    // [J]
  double coordination = 0;      // mean contacts per grain (grain-grain)
  double solid_fraction = 0;    // grain area / box area
};

// Column names in the order of SampleRow's fields.
inline const std::vector<std::string>& SampleRowColumns() {
  static const std::vector<std::string> kColumns = {
      "t", "stage", "cycle", "sigma1", "sigma2", "eps1", "eps2", "gamma", "sliding_fraction",
      "kinetic_energy", "coordination", "solid_fraction"};
  return kColumns;
}

}  // namespace biaxial
