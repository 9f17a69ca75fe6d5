#include "app/run/plots.h"

#include <filesystem>
#include <iostream>

#include "app/io/csv.h"
#include "app/io/plot.h"

namespace app {

namespace fs = std::filesystem;

bool WriteRunPlots(const std::string& run_dir) {
  if (!rio::GnuplotAvailable()) {
    std::cerr << "ratchet: warning: gnuplot not found; no plots written\n";
    return false;
  }
  try {
    const rio::CsvTable ts = rio::ReadCsv((fs::path(run_dir) / "timeseries.csv").string());
    const rio::CsvTable cy = rio::ReadCsv((fs::path(run_dir) / "cycles.csv").string());
    rio::DiagnosticList d;
    const auto cycle = rio::NumericColumn(ts, "cycle", &d);
    const auto s1 = rio::NumericColumn(ts, "sigma1", &d);
    const auto s2 = rio::NumericColumn(ts, "sigma2", &d);
    const auto gamma = rio::NumericColumn(ts, "gamma", &d);
    const auto N = rio::NumericColumn(cy, "cycle", &d);
    const auto gp = rio::NumericColumn(cy, "gamma_p", &d);
    const auto sf = rio::NumericColumn(cy, "sliding_fraction", &d);
    const auto mr = rio::NumericColumn(cy, "M_R", &d);
    const auto zeta = rio::NumericColumn(cy, "zeta", &d);
    d.ThrowIfAny();
    if (N.empty()) return true;
    const int first = 1, last = static_cast<int>(N.back());

    // Loops: a cycle's rows plus the row before them (the end of the previous cycle).
    auto loop = [&](int k, const std::string& title) {
      rio::PlotSeries s;
      s.title = title;
      s.style = "lines";
      for (std::size_t r = 0; r < cycle.size(); ++r) {
        if (static_cast<int>(cycle[r]) != k) continue;
        if (s.x.empty() && r > 0) {
          s.x.push_back(gamma[r - 1]);
          s.y.push_back(s2[r - 1] - s1[r - 1]);
        }
        s.x.push_back(gamma[r]);
        s.y.push_back(s2[r] - s1[r]);
      }
      return s;
    };
    rio::PlotSpec loops;
    loops.title = "Stress-strain loops (Fig. 1)";
    loops.x_label = "gamma = eps_2 - eps_1";
    loops.y_label = "(sigma_2 - sigma_1) / P_0";
    loops.series = {loop(first, "cycle " + std::to_string(first)),
                    loop(last, "cycle " + std::to_string(last))};
    rio::WritePlot(loops, (fs::path(run_dir) / "loops.png").string());

    rio::PlotSpec strain;
    strain.title = "Permanent strain and sliding contacts (Fig. 2)";
    strain.x_label = "cycle N";
    strain.y_label = "gamma_p";
    strain.y2_label = "sliding fraction";
    strain.series = {{"gamma_p", N, gp, "linespoints", false},
                     {"sliding fraction", N, sf, "lines", true}};
    rio::WritePlot(strain, (fs::path(run_dir) / "strain.png").string());

    rio::PlotSpec res;
    res.title = "Resilient modulus and Poisson ratio (Fig. 6)";
    res.x_label = "cycle N";
    res.y_label = "M_R / P_0";
    res.y2_label = "zeta";
    res.series = {{"M_R", N, mr, "linespoints", false}, {"zeta", N, zeta, "linespoints", true}};
    rio::WritePlot(res, (fs::path(run_dir) / "resilient.png").string());
  } catch (const std::exception& e) {
    std::cerr << "ratchet: warning: plots not written: " << e.what() << '\n';
    return false;
  }
  return true;
}

bool WriteMonotonicPlot(const std::string& run_dir,
                        const std::vector<biaxial::MonotonicPoint>& points) {
  if (!rio::GnuplotAvailable()) {
    std::cerr << "ratchet: warning: gnuplot not found; no plots written\n";
    return false;
  }
  try {
    rio::PlotSeries q{"q = sigma_2 - sigma_1", {}, {}, "lines", false};
    rio::PlotSeries v{"eps_v (right axis)", {}, {}, "lines", true};
    for (const biaxial::MonotonicPoint& p : points) {
      q.x.push_back(p.eps_a);
      q.y.push_back(p.q);
      v.x.push_back(p.eps_a);
      v.y.push_back(p.eps_v);
    }
    rio::PlotSpec spec;
    spec.title = "Monotonic loading: deviator and volumetric strain";
    spec.x_label = "axial strain eps_a";
    spec.y_label = "q / P_0";
    spec.y2_label = "eps_v = eps_a + eps_l (compression positive)";
    spec.series = {q, v};
    rio::WritePlot(spec, (fs::path(run_dir) / "monotonic.png").string());
  } catch (const std::exception& e) {
    std::cerr << "ratchet: warning: plots not written: " << e.what() << '\n';
    return false;
  }
  return true;
}

}  // namespace app
