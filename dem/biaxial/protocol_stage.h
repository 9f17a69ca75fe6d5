// The protocol stage's loading and its per-cycle record (docs/scenes.md, "Protocol replay";
// StageDef::protocol in dem/biaxial/definition.h).
//
// A sequence of the table is a ramp of `rest` steps from the previous rest state to its own,
// then its cycles, each a haversine pulse and a rest (AASHTO T 307: "haversine-shaped load
// pulse", (1 - cos)/2, followed by a rest period; the contact stress stays on between pulses):
//
//   sigma_1(t) = sigma3
//   sigma_2(t) = sigma3 + sigma_contact + sigma_cyclic sin^2(pi t / t_pulse),  0 <= t <= t_pulse
//   sigma_2(t) = sigma3 + sigma_contact,                            t_pulse < t <= t_pulse + t_rest
//
// with every stress in units of P0 (the table's divided by stress_scale). All times count in
// whole steps from the stage start, so that a resumed run applies the same targets.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/biaxial/definition.h"

namespace biaxial {

// One completed load cycle of a protocol stage (a row of protocol_record.csv). Stresses [P0],
// strains compression-positive and axial (vertical, the triaxial test's measured strain) from
// the box height H0 at the start of the stage.
struct ProtocolCycle {
  int stage = 0;
  int sequence = 0;            // the table's sequence number (0: conditioning)
  int cycle = 0;               // 1-based within the sequence
  double t_end = 0;            // [t_s] since the stage start
  double sigma3 = 0;           // measured sigma_1, mean over the cycle's steps
  // measured: the amplitude a of sigma_2 = c + a sin^2(pi t / t_pulse) fitted by least squares
  // to the measured sigma_2 over the pulse's steps (the peak of a few hundred grains' wall force
  // is the peak of its fluctuations: +7 % on 64 disks at a 1000 t_s pulse)
  double sigma_d = 0;
  double sigma3_target = 0;    // commanded
  double sigma_d_target = 0;   // commanded sigma_cyclic
  double sigma_contact_target = 0;
  double eps_r = 0;            // recoverable: eps_a where the measured sigma_2 peaked - at the end
  double eps_p = 0;            // permanent: eps_a at the end of the cycle
  double sigma1_error = 0;     // max over the cycle's steps of |sigma_1 - sigma3| / sigma3
};

// The per-step layout of a protocol stage: row r takes Ramp() + cycles_r * Cycle() steps.
struct ProtocolSteps {
  std::int64_t pulse = 0, rest = 0;
  std::int64_t Cycle() const { return pulse + rest; }
  std::int64_t Ramp() const { return rest; }
};

// The targets (sigma_1, sigma_2) [P0] at the end of step `j` (0-based) of cycle phase: in a
// cycle (j < pulse + rest) of row `r`.
struct ProtocolTargets {
  double sigma1 = 1.0, sigma2 = 1.0;
};
ProtocolTargets CycleTargets(const ProtocolStageDef& p, const ProtocolRowDef& r,
                             const ProtocolSteps& s, std::int64_t j);
// The rest state (sigma3, sigma3 + sigma_contact) of row `r` [P0]; before the first row, P0, P0.
ProtocolTargets RestTargets(const ProtocolStageDef& p, const ProtocolRowDef* r);

// M_R of each sequence of `cycles` as T 307 reduces a per-cycle record: the mean of
// sigma_d / eps_r over its last `last` cycles (fewer when it has fewer), in P0; one entry per
// sequence in order of appearance.
struct ProtocolSequenceResult {
  int sequence = 0;
  int cycles = 0;       // cycles run
  int cycles_used = 0;  // averaged
  double sigma3 = 0, sigma_d = 0, M_R = 0;  // means over the cycles used [P0]
};
std::vector<ProtocolSequenceResult> ReduceProtocolCycles(const std::vector<ProtocolCycle>& cycles,
                                                         int last);

}  // namespace biaxial
