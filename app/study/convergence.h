// `ratchet study convergence SCENE.yaml --out DIR` (issue 7; docs/design.md §9; docs/numerics.md): the
// error of every result against the run time it took.
//
// The scene is run over one-at-a-time ladders around it:
//   dt   a fraction of the integrator's stability limit (BiaxialDef::DtLimit), for each integrator,
//        in every stage after the compression (StageDef::dt; the packing is shared);
//   t0   a factor on the scene's loading periods (the quasi-static error);
//   N    a factor on the number of particles;
//   seed replicas of the scene itself (the seed-to-seed spread of one run).
// A rung equal to the scene (t0 x 1, N x 1, the first replica) shares its run ("base"). Every
// case is a member of a sweep (app/sweep/sweep.h) in DIR, so the study runs on threads, resumes and
// isolates a failing case like any sweep. For every result (M_R, zeta, B_L, B_U, A_H_fit,
// strain_rate) and every rung it reports the relative error against the ladder's reference
// (convergence_analysis.h) with a bound from the statistical errors, beside the cycle-to-cycle
// standard error of the run and the seed-to-seed spread, and it names the cheapest rung of each
// ladder whose error bound is within a tolerance.
//
// DIR holds, besides the sweep's index.csv, sweep.resolved.yaml and members/<id>/:
//   study.yaml           the ladders, the results counted and the tolerance (read back by
//                        `ratchet simulate --tolerance --study DIR`)
//   scene.resolved.yaml  the scene studied
//   convergence.csv      one row per rung and result (kConvergenceColumns)
//   convergence.png      work-precision: the largest counted error against wall time, one curve
//                        per knob and integrator (and convergence_<result>.png per result)
//   recommended.yaml     the cheapest setting within the tolerance, and the statistical errors
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "app/study/convergence_analysis.h"
#include "dem/biaxial/definition.h"

namespace app {

// The results a study measures, in their column order, and the summary.yaml keys they come from.
inline constexpr std::size_t kNumResults = 6;
inline constexpr std::array<const char*, kNumResults> kConvergenceResults = {
    "M_R", "zeta", "B_L", "B_U", "A_H_fit", "strain_rate"};

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<double, kNumResults> NoValues() {
  return {kNoValue, kNoValue, kNoValue, kNoValue, kNoValue, kNoValue};
}

// The stage the results come from (the last cyclic one; summary.yaml analyses it), its loading
// period t0, its time step [t_s] and its integrator: what the t0 and dt ladders vary.
std::size_t LastCyclicStage(const biaxial::BiaxialDef& d);
double CyclePeriod(const biaxial::BiaxialDef& d);
double CycleDt(const biaxial::BiaxialDef& d);
dem::IntegratorType CycleIntegrator(const biaxial::BiaxialDef& d);

enum class Knob { kDt, kT0, kN, kReplica };
std::string ToString(Knob k);

struct ConvergenceLadders {
  std::vector<dem::IntegratorType> integrators{dem::IntegratorType::kGear5,
                                               dem::IntegratorType::kVelocityVerlet};
  std::vector<double> dt_fractions{0.8, 0.4, 0.2, 0.1};  // of each integrator's dt limit
  std::vector<double> t0_factors{0.5, 1.0, 2.0, 4.0};    // times the scene's cyclic periods
  std::vector<double> n_factors{0.25, 0.5, 1.0, 2.0};    // times the scene's particles
  // Seeds of the scene itself (scene seed + 0 .. replicas-1) for the seed-to-seed spread. The
  // spread of n runs is itself uncertain by about 1/sqrt(2 (n - 1)): 8 gives +-27 %.
  int replicas = 8;
  // Seeds run at every rung of the dt, t0 and N ladders (scene seed + 0 .. k-1); a rung's value
  // is their mean. For the dt and t0 ladders it averages their errors over k packings; for the
  // N ladder (another sample at every rung) it narrows the seed-to-seed noise by sqrt(k).
  int seeds_per_rung = 1;
  // The results that enter the tolerance (all six are measured and written).
  std::vector<std::string> results{kConvergenceResults.begin(), kConvergenceResults.end()};
  // Three rungs per ladder and four replicas: about half the cost.
  static ConvergenceLadders Quick();
};

// What is wrong with the ladders (empty when nothing): values out of range, repeated values,
// fewer than two replicas, unknown result names.
std::vector<std::string> LadderProblems(const ConvergenceLadders& ladders);

struct ConvergenceCase {
  std::string id;  // "base", "dt-gear5-0.4", "t0-x2", "N-x0.5", "seed-2"
  biaxial::BiaxialDef def;
  std::string refused;  // why def fails Validate(), else ""
};

// A rung of a ladder: which cases run it and its step h (convergence_analysis.h).
struct LadderEntry {
  Knob knob = Knob::kDt;
  dem::IntegratorType integrator = dem::IntegratorType::kGear5;
  double setting = 0.0;            // dt fraction, t0 factor, N factor, or the seed
  double h = 0.0;                  // dt [t_s], 1/t0 [1/t_s], 1/N; 0 for replicas
  std::vector<std::size_t> cases;  // every seed's run (seeds_per_rung; one for replicas)
  // The run at the first seed (whose settings are shown).
  std::size_t case_index() const { return cases.front(); }
};

struct ConvergencePlan {
  biaxial::BiaxialDef scene;
  ConvergenceLadders ladders;
  std::vector<ConvergenceCase> cases;  // distinct runs, "base" first
  std::vector<LadderEntry> entries;    // ladder order: dt per integrator, t0, N, replicas
};

// Throws app::CommandError when the scene has no cyclic stage or the ladders are bad.
ConvergencePlan PlanConvergence(const biaxial::BiaxialDef& scene, const ConvergenceLadders& ladders);

// What one finished case measured (summary.yaml and hysteresis_cycles.csv of its run directory).
struct CaseResult {
  std::string status = "pending";  // "done" or "failed: <reason>"
  std::string regime;              // permanent.regime
  double wall_time_s = kNoValue;
  double steps = kNoValue;
  std::array<double, kNumResults> value = NoValues();
  std::array<double, kNumResults> cycle_stderr = NoValues();  // cycle to cycle in the steady window
};
// Reads DIR/summary.yaml (and DIR/hysteresis_cycles.csv for the per-cycle B_L, B_U, A_H_fit);
// absent figures are NaN. Throws rio::InputError naming the file when it cannot be read.
CaseResult ReadCaseResult(const std::string& run_dir);

// A rung's figures: the mean over its seeds' runs.
struct EntryResult {
  std::string status;  // "done" when every seed's run is, else the first failure or "pending"
  double wall_time_s = kNoValue;  // mean over the seeds, as measured
  double steps = kNoValue;
  // The cost of one run at this setting [s]: its particle-steps (steps x N, mean over the
  // seeds) times the median wall time per particle-step of the study's runs with the same
  // integrator. Robust against a run that shared the machine; the tolerance ranks by it.
  double cost_s = kNoValue;
  int seeds = 0;                                       // finished runs
  std::array<double, kNumResults> value = NoValues();  // mean over the finished seeds
  // Statistical error of `value`: for N rungs (another sample) the replica spread of one run,
  // scaled by sqrt(N_scene / N), over sqrt(seeds); for dt and t0 rungs (they share the
  // compressed packing) or without a spread, the cycle-to-cycle stderr.
  std::array<double, kNumResults> stat_error = NoValues();
};

struct ResultSummary {
  std::string result;
  // Enters the tolerance: measured on the scene itself, more than kNoiseSigmas cycle-to-cycle
  // standard errors away from 0 and, for the strain rate, not in shakedown (where the rate is
  // zero by classification and a relative error means nothing).
  bool counted = false;
  std::string note;  // why not counted
  double base_value = kNoValue;
  double rel_cycle_error = kNoValue;    // base cycle stderr / |base value|
  double rel_replica_error = kNoValue;  // replica std / |replica mean|
};

struct ConvergenceRow {
  std::size_t entry = 0;  // into ConvergencePlan::entries
  std::size_t result = 0;
  double value = kNoValue, cycle_stderr = kNoValue;
  Reference reference;
  // This rung is the reference itself (the finest rung, no extrapolation): its error is not
  // known, rel_error is NaN and the rung is not a candidate for the tolerance.
  bool is_reference = false;
  double rel_error = kNoValue;  // against the reference (the replica mean for replicas)
  // rel_error + kNoiseSigmas sqrt(stat^2 + stat_ref^2) / |reference|: what the error may be
  // given the statistical errors of the rung and of the reference (NaN for replicas).
  double rel_error_bound = kNoValue;
};

struct ConvergenceAnalysis {
  std::vector<CaseResult> cases;       // per plan case
  std::vector<EntryResult> entries;    // per plan entry
  std::vector<ResultSummary> results;  // per kConvergenceResults
  std::vector<ConvergenceRow> rows;    // entry-major, kNumResults per entry
  // The largest relative error over the counted results of an entry (NaN if the case did not
  // finish, a counted result is missing, or the rung is the reference of a counted result).
  std::vector<double> max_error;  // per entry
  std::vector<double> max_bound;  // per entry, the same for rel_error_bound
};

// `case_dirs[i]` is the run directory of plan.cases[i]; `status[i]` its sweep status.
ConvergenceAnalysis AnalyseConvergence(const ConvergencePlan& plan,
                                       const std::vector<std::string>& case_dirs,
                                       const std::vector<std::string>& status);

// The cheapest rung of a ladder (by EntryResult::cost_s) whose counted error bounds are all within
// the tolerance: an error the statistical noise could hide does not count as small.
struct KnobPick {
  bool found = false;
  std::size_t entry = 0;    // valid when found (else the rung with the smallest bound, if any)
  bool any = false;         // some rung finished
  double error = kNoValue;  // its largest counted error
  double bound = kNoValue;  // its largest counted error bound
};

struct Recommendation {
  double tolerance = 0.0;
  KnobPick dt, t0, n;
  bool within() const { return dt.found && t0.found && n.found; }
  // dt.error + t0.error + n.error (the errors of one-at-a-time ladders add), and the bounds.
  double estimated_error = kNoValue;
  double error_bound = kNoValue;
};
Recommendation Recommend(const ConvergencePlan& plan, const ConvergenceAnalysis& a, double tol);

// Files of DIR (see the top of this file). convergence.csv has one row per rung and result:
//   knob, integrator, setting (dt fraction, t0 or N factor, or the seed), case (the first seed's
//   run), seeds, status, dt [t_s], t0 [t_s], particles, seed, wall_time_s, cost_s
//   (EntryResult::cost_s) and steps (mean over the seeds), result, counted (1: enters the
//   tolerance), value (mean over the seeds), stat_error (EntryResult::stat_error), cycle_stderr (of
//   the first seed's run), reference, reference_stat_error, reference_kind (richardson | finest |
//   replica_mean), observed_order, rel_error, rel_error_bound, rel_cycle_error (cycle_stderr /
//   |reference|), rel_replica_error (replica std / |replica mean|, one run's spread), dominant
//   (discretisation when rel_error exceeds kNoiseSigmas combined statistical errors, else
//   statistical), reference_note.
// clang-format off
inline constexpr const char* kConvergenceColumns[] = {
    "knob", "integrator", "setting", "case", "seeds", "status", "dt", "t0", "particles", "seed",
    "wall_time_s", "cost_s", "steps", "result", "counted", "value", "stat_error", "cycle_stderr",
    "reference", "reference_stat_error", "reference_kind", "observed_order", "rel_error",
    "rel_error_bound", "rel_cycle_error", "rel_replica_error", "dominant", "reference_note"};
// clang-format on
std::string ConvergenceCsv(const ConvergencePlan& plan, const ConvergenceAnalysis& a);
std::string RecommendationYaml(const ConvergencePlan& plan,
                               const ConvergenceAnalysis& a,
                               const Recommendation& r);
std::string StudyYaml(const ConvergencePlan& plan, double tolerance);
// Fixed-width report for the terminal.
std::string ConvergenceReport(const ConvergencePlan& plan,
                              const ConvergenceAnalysis& a,
                              const Recommendation& r);

struct ConvergenceOptions {
  std::string out_dir;
  double tolerance = 0.05;  // relative
  int jobs = 0;             // threads (0 = hardware concurrency)
  bool resume = false;
  bool quiet = false;
  // SIGINT/SIGTERM (StopSignals installed by the caller) stop the study's runs at a checkpoint;
  // RunConvergenceStudy then throws CommandError with exit status 128 + signal.
  bool handle_signals = false;
};

struct ConvergenceOutcome {
  ConvergencePlan plan;
  ConvergenceAnalysis analysis;
  Recommendation recommendation;
};

// Runs (or, with resume, completes) the study and writes DIR. Prints the report on `out` unless
// null. Throws CommandError / rio::InputError.
ConvergenceOutcome RunConvergenceStudy(const biaxial::BiaxialDef& scene,
                                       const ConvergenceLadders& ladders,
                                       const ConvergenceOptions& options,
                                       std::ostream* out);

// The plan of a study directory (study.yaml + scene.resolved.yaml), finished or not. Throws
// rio::InputError naming the file and key.
ConvergencePlan ReadConvergencePlan(const std::string& dir);

// A finished study directory read back: its plan (study.yaml + scene.resolved.yaml) and the
// analysis of its members. Throws rio::InputError naming the file and key, or CommandError when
// members have not finished.
struct StudyOnDisk {
  ConvergencePlan plan;
  ConvergenceAnalysis analysis;
};
StudyOnDisk ReadConvergenceStudy(const std::string& dir);

// `ratchet simulate --tolerance`: the scene with the integrator, dt and cyclic periods of the
// cheapest setting within `tol`. Throws CommandError when the study's scene differs from `scene`
// in anything but name, seed, cycle counts, particles, numerics and output, or when no rung of
// the dt or t0 ladder is within tol. `chosen` gets a one-line account.
biaxial::BiaxialDef ApplyTolerance(const biaxial::BiaxialDef& scene,
                               const StudyOnDisk& study,
                               const std::string& study_dir,
                               double tol,
                               std::string* chosen);

}  // namespace app
