#include "app/study/tolerance.h"

#include <filesystem>
#include <iostream>

#include "app/io/atomic_file.h"
#include "app/io/command_error.h"
#include "app/io/csv.h"
#include "app/io/quoted.h"
#include "app/run/stop_signals.h"
#include "app/study/convergence.h"

namespace app {

ToleranceChoice ChooseWithinTolerance(const biaxial::BiaxialDef& scene, const ToleranceRequest& r) {
  ToleranceChoice c;
  c.study = r.study;
  if (c.study.empty()) {
    // No study given: run the default one on this scene (resumable) and use it.
    c.study = (std::filesystem::path(r.out_dir) / "convergence").string();
    ConvergenceOptions o;
    o.out_dir = c.study;
    o.tolerance = r.tolerance;
    o.jobs = r.jobs;
    o.resume = true;
    o.quiet = r.quiet;
    o.handle_signals = true;
    if (!(r.tolerance > 0.0)) throw CommandError("--tolerance must be > 0");
    std::cout << "no --study given: running the convergence study first into " << c.study << "\n";
    const StopSignals signals;
    RunConvergenceStudy(scene, ConvergenceLadders{}, o, r.quiet ? nullptr : &std::cout);
  }
  c.scene = ApplyTolerance(scene, ReadConvergenceStudy(c.study), c.study, r.tolerance, &c.chosen);
  std::cout << "--tolerance: " << c.chosen << "\n";
  return c;
}

void WriteToleranceChoice(const std::string& out_dir, double tolerance, const ToleranceChoice& c) {
  rio::WriteFileAtomically((std::filesystem::path(out_dir) / "tolerance.yaml").string(),
                           "study: " + rio::DoubleQuoted(c.study) +
                               "\ntolerance: " + rio::FormatDouble(tolerance) +
                               "\nchosen: " + rio::DoubleQuoted(c.chosen) + "\n");
}

}  // namespace app
