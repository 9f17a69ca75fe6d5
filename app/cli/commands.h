// The subcommands of `ratchet` (docs/design.md §9). Each RegisterX adds one CLI11 subcommand with its
// options and a callback that does the work. A callback reports failure by throwing:
// rio::InputError for bad input (every diagnostic is printed), CommandError for anything else.
// main() turns either into a one-line reason, the details, and a non-zero exit status.
#pragma once

#include <CLI/CLI.hpp>

#include "app/io/command_error.h"
#include "app/io/version.h"

namespace app {

void RegisterDemo(CLI::App& app);       // ratchet demo       (app/cli/cmd_demo.cc)
void RegisterFit(CLI::App& app);        // ratchet fit        (app/cli/cmd_fit.cc)
void RegisterCalibrate(CLI::App& app);  // ratchet calibrate  (app/cli/cmd_calibrate.cc)
void RegisterLab(CLI::App& app);        // ratchet lab        (app/cli/cmd_lab.cc)
void RegisterExport(CLI::App& app);     // ratchet export     (app/cli/cmd_export.cc)
void RegisterSimulate(CLI::App& app);   // ratchet simulate   (app/cli/cmd_simulate.cc)
void RegisterSweep(CLI::App& app);      // ratchet sweep      (app/cli/cmd_sweep.cc)
void RegisterStudy(CLI::App& app);      // ratchet study      (app/cli/cmd_study.cc)

}  // namespace app
