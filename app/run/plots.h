// PNG plots of a run directory (gnuplot), from its timeseries.csv and cycles.csv:
//   loops.png      stress-strain loops of the first and last cycles (paper Fig. 1)
//   strain.png     gamma_p against N, with the sliding fraction (Fig. 2)
//   resilient.png  M_R and zeta against N (Fig. 6)
//   monotonic.png  q and eps_v against eps_a of the last monotonic stage
#pragma once

#include <string>
#include <vector>

#include "dem/biaxial/monotonic_analysis.h"

namespace app {

// Writes the plots; when gnuplot is missing or fails, prints a warning to stderr and returns
// false (the run's numbers are unaffected).
bool WriteRunPlots(const std::string& run_dir);

// monotonic.png: q [P0] (left axis) and eps_v (right axis) against eps_a, from the points of one
// monotonic stage; a warning and false when gnuplot is missing or fails.
bool WriteMonotonicPlot(const std::string& run_dir,
                        const std::vector<biaxial::MonotonicPoint>& points);

}  // namespace app
