// ratchet study stability [--out DIR] [--quick]   (DESIGN §9; docs/numerics.md)
// (`ratchet study convergence SCENE.yaml --out DIR` is planned, issue 7, and not built yet.)
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/io/atomic_file.h"
#include "app/study_stability.h"

namespace app {

void RegisterStudy(CLI::App& cli) {
  auto* study = cli.add_subcommand("study", "Numerical studies: stability (convergence: planned)");
  study->require_subcommand(1);
  struct Args {
    std::string out = "study";
    bool quick = false;
  };
  auto args = std::make_shared<Args>();
  auto* stab = study->add_subcommand(
      "stability", "Suite of stiff and extreme virtual-lab cases; one row per case (passed, "
                   "refused: <reason> or failed: <diagnosis>); exit 1 if any failed");
  stab->add_option("--out", args->out, "directory for stability.csv (default: study)");
  stab->add_flag("--quick", args->quick, "leave out the slow cases (N = 20000)");
  stab->callback([args]() {
    std::cout << "ratchet study stability" << (args->quick ? " --quick" : "") << "\n";
    const std::vector<StabilityRow> rows = RunStabilitySuite(args->quick, &std::cout);
    std::cout << "\n" << StabilityTable(rows);
    std::filesystem::create_directories(args->out);
    const std::string csv = (std::filesystem::path(args->out) / "stability.csv").string();
    rio::WriteFileAtomically(csv, StabilityCsv(rows));
    std::cout << "wrote " << csv << "\n";
    if (AnyFailed(rows)) {
      throw CommandError("study stability: a case that should have passed did not",
                         "see the rows marked failed in " + csv);
    }
  });
}

}  // namespace app
