// The `monotonic` block of summary.yaml (docs/design.md §8.2): the strength, stiffness and
// dilatancy of the last monotonic stage (dem/biaxial/monotonic_analysis.h), each a number or
// null with its reason, never a silent default.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "dem/biaxial/definition.h"
#include "dem/biaxial/monotonic_analysis.h"

namespace app {

// Writes `monotonic: {...}` into the map being emitted. A value that cannot be measured is
// null with `<key>_reason` (a number) or `reason` (a {value, stderr} map) beside it and is
// listed in *unmeasured ("monotonic.<key>: why").
void WriteMonotonicBlock(YAML::Emitter& e, const biaxial::BiaxialDef& def,
                         const biaxial::MonotonicResult& r, std::vector<std::string>* unmeasured);

// The warning a monotonic stage earns when its measured inertial number exceeded the stage's
// max_inertial_number (empty when it did not): its results are not quasi-static.
std::string InertialWarning(const biaxial::BiaxialDef& def, const biaxial::MonotonicResult& r);

}  // namespace app
