// ratchet simulate SCENE.yaml --out DIR [--resume] [--quiet]   (DESIGN §9)
#include <iostream>

#include "app/commands.h"
#include "app/scene_yaml.h"
#include "app/simulate.h"

namespace app {

void RegisterSimulate(CLI::App& cli) {
  auto* cmd = cli.add_subcommand(
      "simulate", "Run one virtual biaxial test (scene YAML) into a run directory");
  struct Args {
    std::string scene, out;
    bool resume = false, quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scene", args->scene, "scene file (docs/scenes.md); 'default' for the built-in")
      ->required();
  cmd->add_option("--out", args->out, "run directory to write (DESIGN §8)")->required();
  cmd->add_flag("--resume", args->resume, "continue an interrupted run from its last checkpoint");
  cmd->add_flag("--quiet", args->quiet, "no progress display");
  cmd->callback([args]() {
    const lab::BiaxialDef def = args->scene == "default"
                                    ? ParseScene(DefaultSceneYaml(), "default scene")
                                    : ReadScene(args->scene);
    SimulateOptions opt;
    opt.out_dir = args->out;
    opt.resume = args->resume;
    opt.quiet = args->quiet;
    const SimulateOutcome r = Simulate(def, opt);
    if (r.already_done) {
      std::cout << args->out << ": the run is complete already (" << r.summary_path << ")\n";
    } else if (!args->quiet) {
      std::cout << "wrote " << args->out << " (summary: " << r.summary_path << ")\n";
    }
  });
}

}  // namespace app
