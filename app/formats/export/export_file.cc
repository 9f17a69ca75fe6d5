#include "app/formats/export/export_file.h"

#include <iostream>

#include "app/io/atomic_file.h"
#include "app/io/command_error.h"
#include "app/io/output_path.h"

namespace exporter {

void ExportMaterialFile(const ExportOptions& options, const std::string& out) {
  if (!out.empty()) rio::RefuseOutputOverInput(out, {options.material_path}, "--out");
  const material::MaterialFile m = material::ReadMaterialFile(options.material_path);
  ExportResult r;
  try {
    r = Export(m, options);
  } catch (const models::ConversionRefused& e) {
    throw app::CommandError("export refused: " + std::string(e.what()));
  }
  if (out.empty()) {
    std::cout << r.text;
    for (const auto& n : r.notes) std::cerr << "ratchet export: " << n << '\n';
  } else {
    rio::WriteFileAtomically(out, r.text);
    std::cout << "wrote " << out << " (" << ToString(options.format) << ")\n";
    for (const auto& n : r.notes) std::cout << "  " << n << '\n';
  }
}

}  // namespace exporter
