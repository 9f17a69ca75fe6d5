#include "app/cli/registry.h"

#include <algorithm>

#include "app/cli/commands.h"

namespace app {

void RegisterAll(CLI::App& cli) {
  RegisterDemo(cli);
  RegisterSimulate(cli);
  RegisterSweep(cli);
  RegisterFit(cli);
  RegisterCalibrate(cli);
  RegisterLab(cli);
  RegisterExport(cli);
  RegisterStudy(cli);
}

void RunCommand(const std::vector<std::string>& args) {
  CLI::App cli{"ratchet"};
  cli.require_subcommand(1);
  RegisterAll(cli);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses from the back
  cli.parse(reversed);
}

}  // namespace app
