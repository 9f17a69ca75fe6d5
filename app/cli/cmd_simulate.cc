// ratchet simulate SCENE.yaml --out DIR [--resume] [--quiet]   (DESIGN §9)
//          [--tolerance T [--study STUDY_DIR] [--jobs K]]     (issue 7; docs/numerics.md)
#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/flag_number.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/quoted.h"
#include "app/formats/scene_file.h"
#include "app/run/simulate.h"
#include "app/run/stop_signals.h"
#include "app/study/convergence.h"

namespace app {

void RegisterSimulate(CLI::App& cli) {
  auto* cmd = cli.add_subcommand("simulate",
                                 "Run one virtual biaxial test (scene YAML) into a run directory");
  struct Args {
    std::string scene, out, study;
    bool resume = false, quiet = false;
    double tolerance = 0.0;
    int jobs = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scene", args->scene, "scene file (docs/scenes.md); 'default' for the built-in")
      ->required();
  cmd->add_option("--out", args->out, "run directory to write (DESIGN §8)")->required();
  cmd->add_flag("--resume", args->resume, "continue an interrupted run from its last checkpoint");
  cmd->add_flag("--quiet", args->quiet, "no progress display");
  auto* tol = cmd->add_option(
      "--tolerance",
      args->tolerance,
      "target relative error: take the integrator, dt and t0 of the cheapest setting within it "
      "from a convergence study (--study, or one run first into DIR/convergence)")
      ->check(FlagNumber<double>(rio::Range::Positive()));
  cmd->add_option("--study",
                  args->study,
                  "directory of a finished `ratchet study convergence` of this scene")
      ->needs(tol);
  cmd->add_option(
         "--jobs", args->jobs, "runs at once for the study that --tolerance runs without --study")
      ->needs(tol)
      ->check(FlagNumber<int>(rio::Range::AtLeast(0)));
  cmd->callback([args, tol]() {
    lab::BiaxialDef def = args->scene == "default" ? ParseScene(DefaultSceneYaml(), "default scene")
                                                   : ReadScene(args->scene);
    std::string study = args->study, chosen;
    if (tol->count() > 0) {
      if (study.empty()) {
        // No study given: run the default one on this scene (resumable) and use it.
        study = (std::filesystem::path(args->out) / "convergence").string();
        ConvergenceOptions o;
        o.out_dir = study;
        o.tolerance = args->tolerance;
        o.jobs = args->jobs;
        o.resume = true;
        o.quiet = args->quiet;
        o.handle_signals = true;
        if (!(args->tolerance > 0.0)) throw CommandError("--tolerance must be > 0");
        std::cout << "no --study given: running the convergence study first into " << study << "\n";
        const StopSignals signals;
        RunConvergenceStudy(def, ConvergenceLadders{}, o, args->quiet ? nullptr : &std::cout);
      }
      def = ApplyTolerance(def, ReadConvergenceStudy(study), study, args->tolerance, &chosen);
      std::cout << "--tolerance: " << chosen << "\n";
    }
    SimulateOptions opt;
    opt.out_dir = args->out;
    opt.resume = args->resume;
    opt.quiet = args->quiet;
    opt.handle_signals = true;
    const SimulateOutcome r = Simulate(def, opt);
    if (r.signal != 0) {
      throw CommandError(
          args->out + ": interrupted by " + SignalName(r.signal) + "; a checkpoint was written",
          "resume with: ratchet simulate " + args->scene + " --out " + args->out + " --resume",
          128 + r.signal);
    }
    if (!chosen.empty()) {
      // The choice beside the finished run (its scene.resolved.yaml holds the settings).
      rio::WriteFileAtomically((std::filesystem::path(args->out) / "tolerance.yaml").string(),
                               "study: " + rio::DoubleQuoted(study) +
                                   "\ntolerance: " + rio::FormatDouble(args->tolerance) +
                                   "\nchosen: " + rio::DoubleQuoted(chosen) + "\n");
    }
    if (r.already_done) {
      std::cout << args->out << ": the run is complete already (" << r.summary_path << ")\n";
    } else if (!args->quiet) {
      std::cout << "wrote " << args->out << " (summary: " << r.summary_path << ")\n";
    }
    if (!r.unmeasured.empty()) {
      std::string details;
      for (const std::string& u : r.unmeasured) details += (details.empty() ? "" : "\n") + u;
      throw CommandError(args->out + ": the run is incomplete: " +
                             std::to_string(r.unmeasured.size()) +
                             " result(s) could not be measured (null in " + r.summary_path +
                             ", with the reason)",
                         details, kExitIncomplete);
    }
  });
}

}  // namespace app
