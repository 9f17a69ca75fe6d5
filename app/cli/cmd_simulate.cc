// ratchet simulate SCENE.yaml --out DIR [--resume] [--quiet]   (docs/design.md §9)
//          [--tolerance T [--study STUDY_DIR] [--jobs K]]     (issue 7; docs/numerics.md)
#include <memory>
#include <optional>

#include "app/cli/commands.h"
#include "app/cli/flag_number.h"
#include "app/formats/scene_file.h"
#include "app/run/simulate_command.h"
#include "app/study/tolerance.h"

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
  cmd->add_option("--out", args->out, "run directory to write (docs/design.md §8)")->required();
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
    biaxial::BiaxialDef scene = ReadSceneOrDefault(args->scene);
    std::optional<ToleranceChoice> choice;
    if (tol->count() > 0) {
      choice = ChooseWithinTolerance(
          scene, {args->tolerance, args->study, args->out, args->jobs, args->quiet});
      scene = choice->scene;
    }
    RunSimulateCommand(scene, {args->scene, args->out, args->resume, args->quiet}, [&] {
      if (choice) WriteToleranceChoice(args->out, args->tolerance, *choice);
    });
  });
}

}  // namespace app
