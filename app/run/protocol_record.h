// What a protocol stage leaves in the run directory (docs/scenes.md, "Protocol replay";
// docs/models.md, "DEM protocol records"):
//
//   protocol_record.csv  a T 307-style per-cycle record that `ratchet lab` reads with the reader
//                        of laboratory files: a metadata block (what was run, the stress
//                        mapping, `stress_basis: biaxial-2d`, how the test ended), then
//                        sequence, cycle, sigma3 [unit], sigma_d [unit], eps_r, eps_p and the
//                        commanded stresses; stresses in the table's unit (the lab's [P0] times
//                        stress_scale), axial strains from the height at the stage start
//   protocol_run.yaml    the table as run (data/protocols format: the cycles run per sequence),
//                        the protocol to reduce the record against:
//                          ratchet lab DIR/protocol_record.csv --protocol DIR/protocol_run.yaml --out LAB
//   summary.yaml         the `protocol` block: what was run against what the standard asks,
//                        M_R per sequence, the servo's errors, how the test ended
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "dem/biaxial/definition.h"
#include "dem/biaxial/protocol_stage.h"

namespace app {

// The cycles of stage `stage`.
std::vector<biaxial::ProtocolCycle> ProtocolStageCycles(
    const std::vector<biaxial::ProtocolCycle>& cycles, int stage);

// protocol_record.csv of stage `stage` (its cycles; `ended` how the stage ended, its stages.csv
// line), `version` the program's.
std::string ProtocolRecordCsv(const biaxial::BiaxialDef& def, int stage,
                              const std::vector<biaxial::ProtocolCycle>& cycles,
                              const std::string& ended, const std::string& version);

// protocol_run.yaml: the stage's table with the cycles run per sequence.
std::string ProtocolRunYaml(const biaxial::BiaxialDef& def, int stage);

// Writes `protocol: {...}` into the map being emitted; a sequence whose M_R cannot be measured
// (a recoverable strain <= 0) is null with its reason and listed in *unmeasured.
void WriteProtocolBlock(YAML::Emitter& e, const biaxial::BiaxialDef& def, int stage,
                        const std::vector<biaxial::ProtocolCycle>& cycles,
                        const std::string& ended, std::vector<std::string>* unmeasured);

}  // namespace app
