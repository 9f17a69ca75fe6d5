// `ratchet simulate --tolerance T [--study DIR]` (docs/numerics.md): the integrator, dt and t0 of
// the cheapest setting whose results a convergence study puts within T of the converged ones.
// Without --study, the default convergence study of the scene is run first (resumable) into
// OUT/convergence.
#pragma once

#include <string>

#include "dem/biaxial/definition.h"

namespace app {

struct ToleranceRequest {
  double tolerance = 0.0;  // target relative error, > 0
  std::string study;       // a finished study of this scene; empty: run one into out_dir/convergence
  std::string out_dir;     // the run directory the scene is for
  int jobs = 0;            // runs at once for a study run here (0 = every core)
  bool quiet = false;
};

struct ToleranceChoice {
  biaxial::BiaxialDef scene;  // the scene with the chosen settings
  std::string study;      // the study the choice was read from
  std::string chosen;     // the setting, in words
};

// Throws CommandError / rio::InputError when the study cannot be run or read, or no setting
// meets the tolerance.
ToleranceChoice ChooseWithinTolerance(const biaxial::BiaxialDef& scene, const ToleranceRequest& r);

// OUT/tolerance.yaml: the choice, beside the finished run (its scene.resolved.yaml holds the
// settings themselves).
void WriteToleranceChoice(const std::string& out_dir, double tolerance, const ToleranceChoice& c);

}  // namespace app
