// `ratchet study stability` (issue 7; docs/design.md §9): a suite of stiff and extreme virtual-lab cases,
// each built from biaxial::DefaultBiaxial() with a small sample and a short protocol, each ending as
//   passed             finite, bounded energy, stress control holding (StabilityChecks below),
//   refused: <reason>  BiaxialDef::Validate(), the sample builder or a biaxial::RunError stopped it
//                      with a diagnosis (expected for the cases built to be refused),
//   failed: <diagnosis> a case that should have passed did not (or should have been refused and
//                      was not).
// docs/numerics.md has the suite's table, the blow-up measurements and the recommended dt.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "dem/biaxial/definition.h"

namespace app {

enum class StabilityExpect { kPass, kRefuse, kEither };
std::string ToString(StabilityExpect e);

// What "passed" means: every check holds.
struct StabilityChecks {
  double max_energy_balance_error = 0.05;  // |energy_balance_error| of every cycle
  // Stress control holds: in every cycle the rms of sigma_1 / P0 - 1 over the steps is <=
  // max(max_sigma1_rms, sigma1_rms_per_dsigma * dsigma) (the lateral servo lags by a fraction of
  // the amplitude at a short t0) and sigma_1 never leaves (0, 2 P0) (max error < 1; a transient
  // spike after an unfinished compression is allowed, a servo that has lost control is not).
  double max_sigma1_rms = 0.10;
  double sigma1_rms_per_dsigma = 1.0;
  bool need_cycles = true;                 // the protocol has a cyclic stage: M_R, zeta finite
};

struct StabilityCase {
  std::string name;
  std::string what;  // one line: what the case probes
  StabilityExpect expect = StabilityExpect::kPass;
  biaxial::BiaxialDef def;
  StabilityChecks checks;
};

// One run of a definition: how it ended and what it measured.
struct StabilityRun {
  bool refused = false;
  std::string reason;       // refusal reason, or the first failed check ("" when all hold)
  double wall_seconds = 0;
  std::int64_t steps = 0;
  double M_R = 0, zeta = 0;  // the last cycle's (NaN without cycles) [P0], [-]
  double max_sigma1_error = 0, max_sigma1_rms = 0, max_balance_error = 0;
};
StabilityRun RunStabilityDef(const biaxial::BiaxialDef& def, const StabilityChecks& checks,
                             bool validate = true);

struct StabilityRow {
  std::string name, what, expected;
  std::string result;  // "passed" | "refused: ..." | "failed: ..."
  StabilityRun run;
};

// k_n scale invariance (see the .cc): exact for k_n = 1e3 vs 1e3 * 4^15 (t_s scales by 2^15, so
// every product scales exactly in floating point); loose for 1e3 vs 1e12 (round-off, amplified
// by the packing's chaotic dynamics, gives another realisation of the same statistics).
inline constexpr double kExactScaleTolerance = 1e-12;
inline constexpr double kRoundoffScaleTolerance = 0.5;  // relative, M_R
inline constexpr double kRoundoffZetaTolerance = 0.1;   // absolute, zeta

std::vector<StabilityCase> StabilityCases(bool quick);
StabilityRow RunStabilityCase(const StabilityCase& c);
// The whole suite (cases, then the k_n scale-invariance row); one line per case on `progress`.
std::vector<StabilityRow> RunStabilitySuite(bool quick, std::ostream* progress);

std::string StabilityTable(const std::vector<StabilityRow>& rows);  // fixed-width text
std::string StabilityCsv(const std::vector<StabilityRow>& rows);
bool AnyFailed(const std::vector<StabilityRow>& rows);

// `ratchet study stability`: the suite with its progress and table on `out`, written to
// OUT_DIR/stability.csv; throws CommandError (after writing) when a case that should have
// passed did not.
void RunStabilityStudy(bool quick, const std::string& out_dir, std::ostream& out);

// Smallest dt [t_s] in [lo, hi] at which `def` (its own stages, Validate() bypassed) is stopped
// by a guard, by bisection over `iterations` runs; lo must run, hi must blow up (else NaN).
double MeasureBlowUpDt(biaxial::BiaxialDef def, double lo, double hi, int iterations);

}  // namespace app
