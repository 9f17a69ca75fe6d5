// `ratchet study paper`: the laws of García-Rojo, Alonso-Marroquín & Herrmann, Phys. Rev. E 72,
// 041302 (2005), Figs. 7-15 and Eq. 27, reproduced with the virtual lab and fitted with the
// product's own calibration code (docs/reproduction.md).
//
// The study is data: a definition directory (data/sweeps/paper/) holds `laws.yaml` (each law:
// the sweep whose runs it uses, the result and factor, the paper's value and band) and one sweep
// file per figure, with every interpretation of the paper written next to its value. The study
//  1. prepares each sweep's packing once: when the sweep's base scene asks its compression for a
//     solid fraction (docs/scenes.md, Sample preparation), a compression-only run searches the
//     preparation friction (DIR/<sweep>/preparation/), and every member is then compressed at
//     that friction, so the members of one seed share one packing and the search is paid once;
//  2. runs the sweeps (DIR/<sweep>/runs/, `ratchet sweep` underneath: threads, resume, a
//     failing member isolated) within the CPU budget: sweeps run in the order of laws.yaml, and
//     one whose estimated cost exceeds what is left of the budget is not started (the report
//     says what it would need; finished runs of earlier invocations are kept and used);
//  3. fits every law (app/calibrate/run_laws.h) and writes DIR/reproduction.csv (columns law, paper_value,
//     paper_band, value, stderr, runs, cycles, verdict), one PNG per figure (DIR/fig<F>.png: our
//     runs with their error bars, our fit, the paper's law), DIR/report.md and DIR/study.yaml.
// Verdicts: `within` when |value - paper| <= band with stderr <= max_stderr; `outside` when
// |value - paper| > band + 2 stderr with stderr <= max_stderr; `unresolved` otherwise, with
// what it would take (runs, CPU-hours) in the report.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace app {

struct PaperStudyOptions {
  std::string out_dir;
  std::string definition_dir;  // laws.yaml and the sweeps; default: the source tree's
  std::set<std::string> figures;  // empty: all
  double budget_cpu_hours = 8.0;  // for runs not yet done
  int jobs = 0;                   // runs at once; 0 = the number of cores
  bool resume = false;
  bool quiet = false;
};

// One law's row of reproduction.csv and what the report says of it.
struct LawOutcome {
  std::string law, figure;
  double paper_value = 0.0, paper_band = 0.0;
  double value = 0.0, stderr_ = 0.0;  // NaN when not measured
  int runs = 0;
  std::string cycles;   // cycles per run, "60" or "40-60"
  std::string verdict;  // within, outside, unresolved
  std::vector<std::string> notes;
};

struct PaperStudyResult {
  std::vector<LawOutcome> laws;
  std::string reproduction_csv, report_md;
};

// The definition directory of the source tree (data/sweeps/paper).
std::string DefaultPaperStudyDefinition();

// What a particle-step of a run costs, for the budget [CPU s]: the median over the study's
// finished runs in out_dir (DIR/<sweep>/runs/members/*/summary.yaml: run.wall_time_s /
// (run.steps * run.particles); a member runs on one thread) when at least three have run, else a
// fixed figure rounded up from this project's machines (2e-7 s). *runs: how many it measured (0
// when the fixed figure is used).
double CostPerParticleStep(const std::string& out_dir, int* runs);

// Runs (or resumes) the study. Throws rio::InputError for a bad definition (file:line:col and
// key) and app::CommandError when DIR holds another study or holds one without --resume.
PaperStudyResult RunPaperStudy(const PaperStudyOptions& options);

// `ratchet study paper`: RunPaperStudy, then one line per law (verdict, value and the paper's)
// and the files written, on `out`.
void RunAndReportPaperStudy(const PaperStudyOptions& options, std::ostream& out);

}  // namespace app
