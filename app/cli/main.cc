// ratchet: calibrate constitutive models of unbound granular layers from cyclic loading, with a
// 2D DEM virtual laboratory. One executable, one subcommand per job (docs/design.md §9).
#include <glog/logging.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/registry.h"
#include "app/io/diagnostics.h"

namespace {

int Fail(const std::string& reason, const std::string& details) {
  std::cerr << "ratchet: error: " << reason << '\n';
  if (!details.empty()) std::cerr << details << '\n';
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  // Ceres logs through glog to stderr what the program reports itself (a covariance that cannot
  // be computed is a warning of the fit: calibration/curve_fit.cc); only a fatal message is
  // printed, unless GLOG_minloglevel asks for more (a developer's setting).
  if (std::getenv("GLOG_minloglevel") == nullptr) FLAGS_minloglevel = google::GLOG_FATAL;
  CLI::App cli{"ratchet " + std::string(app::Version()) +
               ": calibrate resilient and permanent-deformation models of unbound granular "
               "materials from cyclic loading (DEM virtual lab or laboratory records)"};
  cli.set_version_flag("--version", std::string(app::Version()));
  cli.require_subcommand(1);
  app::RegisterAll(cli);
  // A misspelt subcommand: CLI11 would only say that one is required.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : cli.get_subcommands({})) names.push_back(sub->get_name());
    const std::string word = argv[1];
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      const std::string guess = rio::ClosestMatch(word, names);
      return Fail("unknown subcommand '" + word + "'" +
                      (guess.empty() ? std::string() : " (did you mean '" + guess + "'?)"),
                  "the subcommands are: " + list + "; see ratchet --help");
    }
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  } catch (const rio::InputError& e) {
    const auto& ds = e.diagnostics();
    std::string details;
    for (std::size_t i = 1; i < ds.size(); ++i) details += (i > 1 ? "\n" : "") + ds[i].ToString();
    const std::string reason = ds.empty() ? std::string(e.what()) : ds[0].ToString();
    return Fail(ds.size() > 1 ? reason + " (and " + std::to_string(ds.size() - 1) + " more)" : reason,
                details);
  } catch (const app::CommandError& e) {
    std::cerr << "ratchet: error: " << e.what() << '\n';
    if (!e.details().empty()) std::cerr << e.details() << '\n';
    return e.exit_code();
  } catch (const std::exception& e) {
    return Fail(e.what(), "");
  }
  return 0;
}
