// The job of `ratchet export` (docs/export.md): read a material file, export it in one format
// (export.h) and write the result to a file atomically or to standard output.
#pragma once

#include <string>

#include "app/formats/export/export.h"

namespace exporter {

// Reads options.material_path (rio::InputError on a bad file) and exports it. With `out` empty
// the text goes to stdout and the notes to stderr; otherwise `out` is written atomically (never
// over the material file) and "wrote OUT (FORMAT)" and the notes go to stdout. A conversion the
// model does not allow throws app::CommandError "export refused: ...".
void ExportMaterialFile(const ExportOptions& options, const std::string& out);

}  // namespace exporter
