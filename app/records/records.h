// Laboratory records of repeated-load triaxial tests and their reduction (AASHTO T 307).
//
// Three kinds of CSV are recognised by their columns (a column may carry its unit in the header,
// "sigma3 [kPa]" or "eps_r [%]"):
//   per-cycle    sequence, cycle, sigma3, sigma_d, eps_r (or two LVDTs eps_r_1, eps_r_2:
//                averaged, flagged when > 10 % apart) [, eps_p]
//                sigma_d = cyclic deviator stress, eps_r = resilient (recovered) axial strain,
//                eps_p = accumulated permanent axial strain
//   time series  time, confining_pressure, and axial_stress or (load, area), and axial_strain or
//                (deformation, length) or two LVDTs (deformation_1, deformation_2, length:
//                averaged, flagged when their resilient deformations differ by > 10 %);
//                optional sequence. Cycles are detected from the
//                deviator pulses, sequences from changes of the stress state (docs/models.md).
//   DEM cycles   cycle, gamma_p (a run directory's cycles.csv): permanent strain only, for the
//                shakedown range
//   per-sequence sequence, sigma3, sigma_d, M_R [, M_R_sd, cycles] (an LTPP-style summary: one
//                row per sequence, M_R already the mean of its last cycles; no cycle column)
// Strain units: dimensionless ("1", "-", "mm/mm", "in/in"), "%" or "microstrain"/"ue".
// Stress units: kPa, MPa, psi; unlabelled stress columns are in RecordOptions::units, and
// refused when it is not given (no unit is assumed). Column names, aliases, metadata block,
// separators: app/lab/lab_table.h.
//
// Problems are reported, never dropped: a missing column, a cell that is not a finite number,
// mixed stress units are errors naming file, line and column (rio::InputError); with
// skip_bad_rows a bad row is instead excluded and listed in LabRecords::skipped. A sequence that
// deviates from the protocol, is truncated or has too few cycles is flagged in its result.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/formats/lab_table.h"
#include "app/formats/protocol.h"
#include "models/numbers.h"
#include "models/permanent.h"
#include "models/stress_mapping.h"
#include "models/units.h"

namespace records {

using models::kNaN;  // "not recorded" (models/numbers.h)

struct CycleRecord {
  int sequence = 0;
  long cycle = 0;         // 1-based within its sequence
  double sigma3 = 0.0;    // confining stress
  double sigma_d = 0.0;   // cyclic deviator stress
  double eps_r = 0.0;     // resilient axial strain (dimensionless)
  double eps_p = kNaN;    // permanent axial strain (dimensionless), NaN when not recorded
  int line = 0;           // line of the CSV row (per-cycle) or of the cycle's first sample
};

enum class RecordKind { kPerCycle, kTimeSeries, kDemCycles, kPerSequence };

// One row of a per-sequence summary.
struct SequenceSummary {
  int sequence = 0;
  double sigma3 = 0.0, sigma_d = 0.0, M_R = 0.0;
  double M_R_sd = kNaN;  // NaN when not given
  long cycles = 0;       // load applications, 0 when not given
  int line = 0;
};

struct LabRecords {
  std::string file;
  RecordKind kind = RecordKind::kPerCycle;
  models::StressUnit unit = models::StressUnit::kKPa;  // of every stress below
  bool has_eps_p = false;
  bool sequences_detected = false;  // time series without a sequence column (see AlignSequences)
  // The invariants theta and tau_oct of the reduction (docs/design.md §5): triaxial, unless the
  // metadata block holds a line `stress_basis: biaxial-2d` (a DEM protocol record,
  // app/run/protocol_record.h), whose theta is 2 sigma3 + sigma_d.
  models::StressBasis basis = models::StressBasis::kTriaxial;
  std::vector<CycleRecord> cycles;
  std::vector<SequenceSummary> summaries;  // kPerSequence only
  std::vector<std::string> notes;    // what was detected (time series), units found
  std::vector<std::string> metadata;  // the file's metadata block (lines before the header)
  std::vector<std::string> flags;     // record-level flags (two LVDTs that disagree)
  std::vector<std::string> skipped;  // rows excluded with skip_bad_rows, with the reason
};

struct RecordOptions {
  std::optional<models::StressUnit> units;  // unit of unlabelled stress columns (no default:
                                            // unlabelled columns without it are refused)
  TableFormat format;                       // separator and decimal mark (app/formats/lab_table.h)
  bool skip_bad_rows = false;
  // Time-series cycle detection: a pulse is a run of samples above
  // rest + threshold * (peak - rest), rest and peak from a window of `window_s` seconds.
  double pulse_threshold = 0.5;
  double window_s = 3.0;
  // A new sequence starts when sigma3 or sigma_d of a cycle differs from the running mean of the
  // current sequence by more than this fraction (time series without a sequence column).
  double sequence_change = 0.08;
};

LabRecords ReadRecords(const std::string& path, const RecordOptions& options);
LabRecords ParseRecords(const std::string& text, const std::string& name, const RecordOptions& options);

// Detected sequences (time series without a sequence column) are numbered 0, 1, ... in order of
// appearance. This renumbers them to line up with the protocol: the first detected sequence
// becomes protocol row s0, the next s0 + 1, ..., with s0 the row that minimises the summed
// |ln(sigma3 / sigma3_protocol)| + |ln(sigma_d / sigma_cyclic_protocol)|. Returns s0 (the protocol
// sequence number of the first block); does nothing and returns -1 when sequences were not
// detected.
int AlignSequences(LabRecords* records, const Protocol& protocol);

// --- Reduction -------------------------------------------------------------------------------

struct SequenceResult {
  int sequence = 0;
  long cycles = 0;       // cycles recorded
  int cycles_used = 0;   // cycles averaged (the last `last_cycles_averaged`)
  double sigma3 = 0.0;   // means over the cycles used
  double sigma_d = 0.0;
  double theta = 0.0;    // sigma_d + 3 sigma3 (biaxial-2d records: sigma_d + 2 sigma3)
  double tau_oct = 0.0;  // sqrt(2)/3 sigma_d
  double M_R = 0.0;      // mean of sigma_d / eps_r over the cycles used (AASHTO T 307)
  double M_R_sd = 0.0;   // sample standard deviation of those values (0 for one cycle)
  double eps_p_end = kNaN;  // permanent strain at the last cycle
  std::optional<ProtocolSequence> protocol;  // the protocol row of this sequence number
  bool conditioning = false;
  bool usable = true;  // used in fits: not conditioning, enough cycles, not truncated
  std::vector<std::string> flags;
};

struct ShakedownResult {
  int sequence = 0;          // sequence (or 0 for a single-stage record)
  double eps_p_first = 0.0;  // eps_p at criteria.first_cycle (interpolated)
  double eps_p_last = 0.0;   // eps_p at criteria.last_cycle
  models::ShakedownRange range = models::ShakedownRange::kA;
  std::string criterion;     // the thresholds in words
};

struct Reduction {
  std::vector<SequenceResult> sequences;
  std::vector<ShakedownResult> shakedown;  // one per sequence reaching last_cycle
  std::string shakedown_note;              // why there is none, when empty
  std::vector<std::string> flags;          // file-level flags
};

Reduction Reduce(const LabRecords& records, const Protocol& protocol);

// Shakedown range from a permanent-strain series eps_p(N) (N increasing). nullopt, with the
// reason in *why, when the series does not reach criteria.last_cycle.
std::optional<ShakedownResult> ShakedownFromSeries(const std::vector<double>& cycles,
                                                   const std::vector<double>& eps_p,
                                                   const models::ShakedownCriteria& criteria,
                                                   std::string* why);

// Words for the criteria ("Werkmeister ...; to be checked against EN 13286-7").
std::string DescribeCriteria(const models::ShakedownCriteria& c);

}  // namespace records
