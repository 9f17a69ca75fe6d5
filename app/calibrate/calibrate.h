// The job of `ratchet calibrate` (docs/design.md §9; docs/calibration.md): fit one model to table
// CSVs or to run directories (a sweep directory stands for its finished members) and write it
// into a material file through app/formats/material_file.h, so that `ratchet export` reads
// exactly what is written. Beside the material file: MATERIAL_<model>.png (the data and the
// fitted law) and, for the resilient models, MATERIAL_<model>_predicted.png.
//
// A fit the data cannot support is refused (CommandError with the reason and, when a point is
// to blame, its file and line), unless `force`, which writes it with the reason in `warnings`.
// Bad input throws rio::InputError naming file, line and key.
#pragma once

#include <string>

#include "app/calibrate/options.h"

namespace app {

// The command line that repeats this fit, as the material file's provenance records it: the
// inputs and every option that is not at its default, numbers in their shortest exact form, an
// argument with a character outside [A-Za-z0-9_./:=,+-] in single quotes. (--quiet is left out:
// it changes nothing written.)
std::string CalibrateCommandLine(const CalibrateOptions& options);

// Runs the job: refuses --out over an input, holds the material file's lock while it reads,
// adds or replaces this model and writes it back, writes the plots, reports on stdout.
void Calibrate(const CalibrateOptions& options);

}  // namespace app
