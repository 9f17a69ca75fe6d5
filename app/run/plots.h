// PNG plots of a run directory (gnuplot), from its timeseries.csv and cycles.csv:
//   loops.png      stress-strain loops of the first and last cycles (paper Fig. 1)
//   strain.png     gamma_p against N, with the sliding fraction (Fig. 2)
//   resilient.png  M_R and zeta against N (Fig. 6)
#pragma once

#include <string>

namespace app {

// Writes the plots; when gnuplot is missing or fails, prints a warning to stderr and returns
// false (the run's numbers are unaffected).
bool WriteRunPlots(const std::string& run_dir);

}  // namespace app
