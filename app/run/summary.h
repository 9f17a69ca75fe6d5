// summary.yaml of a run directory (docs/design.md §8): every result with its error.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "dem/biaxial/definition.h"
#include "dem/biaxial/cycle_analysis.h"
#include "dem/biaxial/monotonic_analysis.h"
#include "dem/biaxial/protocol_stage.h"

namespace app {

struct RunFacts {
  long long steps = 0;
  double wall_time_s = 0;   // the only key that differs between a straight and a resumed run
  int particles = 0;
  std::vector<std::string> stage_lines;  // "compression: equilibrium: ..." per finished stage
  std::vector<std::string> warnings;
  double solid_fraction_start = biaxial::kNaN;  // Phi at the start of cyclic loading [-]
  double preparation_friction = 0.0;        // mu_p of a prepared compression; 0 = none
  int preparation_trials = 0;               // trial compressions of a solid-fraction search
  // The last monotonic stage's results (stage < 0: none ran): the `monotonic` block.
  biaxial::MonotonicResult monotonic;
  // The last protocol stage that ran (-1: none) and its cycles: the `protocol` block.
  int protocol_stage = -1;
  std::vector<biaxial::ProtocolCycle> protocol;
  std::string protocol_ended;  // how that stage ended (its stages.csv line)
};

// The steady-state analysis of the last cyclic stage of `cycles` (empty when none ran).
biaxial::SteadyState AnalyseLastCyclicStage(const biaxial::BiaxialDef& def,
                                        const std::vector<biaxial::CycleRecord>& cycles,
                                        std::vector<biaxial::CycleRecord>* stage_cycles);

// The node of a parsed summary.yaml at a key path ({"resilient", "M_R"}), or an undefined node
// when a key on the way is absent or a step is not a map. A {value, stderr} map is returned whole.
YAML::Node SummaryNode(const YAML::Node& root, std::initializer_list<const char*> path);

// The YAML text of summary.yaml. The `hysteresis` block is left empty ({}) for `ratchet fit`.
// It holds no NaN or inf: a result that cannot be measured (no steady window, a non-finite
// value) is null with a `reason` beside it, and is listed in *unmeasured ("M_R: why") when
// given, so that the caller can report the run as incomplete.
std::string SummaryYaml(const biaxial::BiaxialDef& def,
                        const std::vector<biaxial::CycleRecord>& cycles,
                        const RunFacts& facts,
                        std::vector<std::string>* unmeasured = nullptr);

}  // namespace app
