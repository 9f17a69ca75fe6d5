// ratchet study stability [--out DIR] [--quick]                      (docs/design.md §9; docs/numerics.md)
// ratchet study convergence SCENE.yaml --out DIR [--tolerance T] [--quick] [--jobs K] [--resume]
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/flag_number.h"
#include "app/formats/scene_file.h"
#include "app/run/stop_signals.h"
#include "app/study/convergence.h"
#include "app/study/paper.h"
#include "app/study/stability.h"

namespace app {

namespace {

void RegisterStability(CLI::App* study) {
  struct Args {
    std::string out = "study";
    bool quick = false;
  };
  auto args = std::make_shared<Args>();
  auto* stab = study->add_subcommand(
      "stability",
      "Suite of stiff and extreme virtual-lab cases; one row per case (passed, "
      "refused: <reason> or failed: <diagnosis>); exit 1 if any failed");
  stab->add_option("--out", args->out, "directory for stability.csv (default: study)");
  stab->add_flag("--quick", args->quick, "leave out the slow cases (N = 20000)");
  stab->callback([args]() { RunStabilityStudy(args->quick, args->out, std::cout); });
}

void RegisterConvergence(CLI::App* study) {
  struct Args {
    std::string scene, out;
    ConvergenceOptions opt;
    bool quick = false;
    std::vector<std::string> integrators, results;
    std::vector<double> dt, t0, n;
    int replicas = 0, seeds_per_rung = 0;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = study->add_subcommand(
      "convergence",
      "Error of every result against run time over ladders of dt, t0, N and the integrator, "
      "with the statistical errors beside; names the cheapest setting within --tolerance");
  cmd->add_option("scene", args->scene, "scene file (docs/scenes.md); 'default' for the built-in")
      ->required();
  cmd->add_option("--out", args->opt.out_dir, "study directory to write (docs/numerics.md)")
      ->required();
  cmd->add_option("--tolerance",
                  args->opt.tolerance,
                  "relative error a setting must stay within (default 0.05)")
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--jobs", args->opt.jobs, "runs at once (default: the number of cores)")
      ->check(FlagNumber<int>(rio::Range::AtLeast(0)));
  cmd->add_flag("--resume",
                args->opt.resume,
                "continue an interrupted study, or analyse a finished one again (--tolerance "
                "and --results may change)");
  cmd->add_flag("--quiet", args->opt.quiet, "no progress display");
  cmd->add_flag("--quick", args->quick, "three rungs per ladder and four replicas");
  cmd->add_option("--integrators", args->integrators, "integrators of the dt ladder (gear5,verlet)")
      ->delimiter(',')
      ->check(CLI::IsMember(dem::IntegratorTypeNames()));
  cmd->add_option("--dt-fractions", args->dt, "dt ladder, fractions of the stability limit")
      ->delimiter(',')
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--t0-factors", args->t0, "t0 ladder, factors on the scene's loading period")
      ->delimiter(',')
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--n-factors", args->n, "N ladder, factors on the scene's particles")
      ->delimiter(',')
      ->check(FlagNumber<double>(rio::Range::Positive()));
  auto* replicas = cmd->add_option(
      "--replicas", args->replicas, "seeds of the seed-to-seed spread (>= 2; default 8)")
      ->check(FlagNumber<int>(rio::Range::AtLeast(2)));
  auto* seeds = cmd->add_option("--seeds-per-rung",
                                args->seeds_per_rung,
                                "seeds averaged at every rung (default 1), at that many times "
                                "the cost: averages the dt and t0 errors over packings and "
                                "narrows the N ladder's noise")
      ->check(FlagNumber<int>(rio::Range::AtLeast(1)));
  cmd->add_option("--results",
                  args->results,
                  "results that enter the tolerance (default: M_R,zeta,B_L,B_U,A_H_fit,"
                  "strain_rate)")
      ->delimiter(',');
  cmd->callback([args, replicas, seeds]() {
    const biaxial::BiaxialDef scene = ReadSceneOrDefault(args->scene);
    ConvergenceLadders l = args->quick ? ConvergenceLadders::Quick() : ConvergenceLadders{};
    if (!args->integrators.empty()) {
      l.integrators.clear();
      for (const std::string& s : args->integrators) {
        l.integrators.push_back(*dem::IntegratorTypeFromString(s));  // checked by IsMember
      }
    }
    if (!args->dt.empty()) l.dt_fractions = args->dt;
    if (!args->t0.empty()) l.t0_factors = args->t0;
    if (!args->n.empty()) l.n_factors = args->n;
    if (replicas->count() > 0) l.replicas = args->replicas;  // checked by PlanConvergence
    if (seeds->count() > 0) l.seeds_per_rung = args->seeds_per_rung;
    if (!args->results.empty()) l.results = args->results;
    const StopSignals signals;  // Ctrl-C: the running cases checkpoint, --resume continues
    ConvergenceOptions o = args->opt;
    o.handle_signals = true;
    RunConvergenceStudy(scene, l, o, &std::cout);
  });
}

// ratchet study paper --out DIR [--figures 7,9b,...] [--budget H] [--jobs K] [--resume]
void RegisterPaper(CLI::App* study) {
  auto* cmd = study->add_subcommand(
      "paper", "Reproduce the paper's laws (Figs. 7-15, Eq. 27) and compare (docs/reproduction.md)");
  auto opt = std::make_shared<PaperStudyOptions>();
  auto figures = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--out", opt->out_dir, "study directory to write")->required();
  cmd->add_option("--figures", *figures, "figures to reproduce (default: every law of laws.yaml)")
      ->delimiter(',');
  cmd->add_option("--budget", opt->budget_cpu_hours,
                  "CPU-hours the runs not yet done may take (default 8); a sweep that needs more "
                  "is not started, and the report says what it would need")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--jobs", opt->jobs, "runs at once (default: the number of cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--definition", opt->definition_dir,
                  "directory of laws.yaml and the sweep files (default: data/sweeps/paper)");
  cmd->add_flag("--resume", opt->resume, "continue a study in DIR (finished runs are kept)");
  cmd->add_flag("--quiet", opt->quiet, "no progress display");
  cmd->callback([opt, figures]() {
    opt->figures = {figures->begin(), figures->end()};
    RunAndReportPaperStudy(*opt, std::cout);
  });
}

}  // namespace

void RegisterStudy(CLI::App& cli) {
  auto* study = cli.add_subcommand("study", "Numerical studies: convergence, stability, the paper");
  study->require_subcommand(1);
  RegisterConvergence(study);
  RegisterStability(study);
  RegisterPaper(study);
}

}  // namespace app
