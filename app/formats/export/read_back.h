// Readers for ratchet's export formats, so that every export can be read back and evaluated
// against the material it came from (tests/app/formats/export_test.cc), and so that scripts can use
// the files. Each throws rio::InputError naming the file, line and key on anything unexpected.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/formats/material_file.h"
#include "models/coefficients.h"

namespace exporter {

// "key = value" files (kenlayer, gt-pave, mepdg, design-modulus): '#' comments, quoted strings
// unescaped, other lines (NLCARD) kept under their first word.
struct KeyValues {
  std::string file;
  std::map<std::string, std::string> values;
  std::map<std::string, int> lines;  // 1-based line of each key
  std::map<std::string, std::vector<std::string>> records;  // "NLCARD" -> its fields

  const std::string& Text(const std::string& key) const;  // throws InputError when absent
  double Number(const std::string& key) const;            // throws InputError when not a number
};
KeyValues ParseKeyValues(const std::string& text, const std::string& name);

struct LayerCard {
  models::ModelCoefficients coefficients;  // k-theta or uzan, unnormalised, psi
  double poisson_ratio = 0.0;
  std::string conversion;  // "exact" | "approximate"
};
LayerCard ReadKenlayer(const std::string& text, const std::string& name);
// Also checks that the NLCARD line agrees with the keys.
LayerCard ReadGtPave(const std::string& text, const std::string& name);
models::ModelCoefficients ReadMepdgCard(const std::string& text, const std::string& name);

// The material card (card-yaml, or card-json: JSON is read as YAML) back into a material file.
material::MaterialFile ReadCard(const std::string& text, const std::string& name);

// The csv export back into one ModelCoefficients per model (stderr in `errors`, same order).
struct CsvModel {
  std::string material;
  models::ModelCoefficients coefficients;
  std::vector<double> errors;
};
std::vector<CsvModel> ReadCsvExport(const std::string& text, const std::string& name);

}  // namespace exporter
