// One row of the time series of a biaxial run (timeseries.csv, docs/design.md §8).
#pragma once

#include <string>
#include <vector>

namespace biaxial {

struct SampleRow {
  double t = 0;                 // time since the start of the run [t_s]
  int stage = 0;                // index into BiaxialDef::stages
  int cycle = 0;                // 1-based cycle of a cyclic stage (the one under way), or of the
                                // protocol stage's sequence (0 in its ramp); 0 otherwise
  double sigma1 = 0;            // horizontal wall stress [P0]
  double sigma2 = 0;            // vertical wall stress [P0]
  double eps1 = 0;              // compression-positive strains since the start of cyclic loading
  double eps2 = 0;              // (0 before it: L0 is taken there)
  double gamma = 0;             // eps2 - eps1 (Eq. 13)
  double sliding_fraction = 0;  // contacts with |f_t| = mu f_n / all contacts
  double kinetic_energy = 0;    // [J]
  double coordination = 0;      // mean contacts per grain (grain-grain)
  double solid_fraction = 0;    // grain area / box area
  // The columns of a monotonic stage (dem/biaxial/monotonic_analysis.h); written empty in the
  // rows of other stages (monotonic = false).
  bool monotonic = false;
  double eps_a = 0;             // axial strain since the stage start
  double eps_v = 0;             // volumetric strain eps_a + eps_l since the stage start
  double q = 0;                 // sigma2 - sigma1 [P0]
  double p = 0;                 // (sigma1 + sigma2) / 2 [P0]
  double friction_angle = 0;    // mobilised friction angle, sin phi = q / (2 p) [deg]
  double inertial_number = 0;   // I = eps_a' d sqrt(rho / P) [-]
  // The protocol stage's column: the table's sequence number (0: conditioning) the row belongs
  // to; written empty in the rows of other stages (protocol = false).
  bool protocol = false;
  int sequence = 0;
};

// Column names in the order of SampleRow's fields.
inline const std::vector<std::string>& SampleRowColumns() {
  static const std::vector<std::string> kColumns = {
      "t", "stage", "cycle", "sigma1", "sigma2", "eps1", "eps2", "gamma", "sliding_fraction",
      "kinetic_energy", "coordination", "solid_fraction", "eps_a", "eps_v", "q", "p",
      "friction_angle", "inertial_number", "sequence"};
  return kColumns;
}

}  // namespace biaxial
