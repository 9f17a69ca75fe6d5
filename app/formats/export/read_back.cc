#include "app/formats/export/read_back.h"

#include <cmath>
#include <sstream>

#include "app/formats/export/export.h"
#include "app/formats/material_blocks.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/io/yaml_reader.h"
#include "models/numbers.h"

namespace exporter {

namespace {

using rio::Trim;

bool ParseNumber(const std::string& s, double* x) {
  if (s.empty()) return false;
  char* end = nullptr;
  *x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

const std::string& KeyValues::Text(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end()) throw rio::InputError(file, "missing key '" + key + "'");
  return it->second;
}

double KeyValues::Number(const std::string& key) const {
  const std::string& t = Text(key);
  double x = 0.0;
  if (!ParseNumber(t, &x)) {
    throw rio::InputError({{file, lines.at(key), 0, key, "expected a number, got '" + t + "'"}});
  }
  return x;
}

KeyValues ParseKeyValues(const std::string& text, const std::string& name) {
  KeyValues kv;
  kv.file = name;
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto eq = t.find(" = ");
    if (eq == std::string::npos) {
      std::istringstream words(t);
      std::string head, w;
      words >> head;
      std::vector<std::string> fields;
      while (words >> w) fields.push_back(w);
      kv.records[head] = fields;
      continue;
    }
    const std::string key = Trim(t.substr(0, eq));
    std::string value = Trim(t.substr(eq + 3));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
      std::string u;
      for (std::size_t i = 1; i + 1 < value.size(); ++i) {
        if (value[i] == '\\' && i + 2 < value.size()) ++i;
        u += value[i];
      }
      value = u;
    }
    if (kv.values.count(key)) {
      throw rio::InputError({{name, n, 0, key, "duplicate key"}});
    }
    kv.values[key] = value;
    kv.lines[key] = n;
  }
  return kv;
}

namespace {

void Expect(const KeyValues& kv, const std::string& key, const std::string& want) {
  if (kv.Text(key) != want) {
    throw rio::InputError({{kv.file, kv.lines.at(key), 0, key,
                            "expected '" + want + "', got '" + kv.Text(key) + "'"}});
  }
}

}  // namespace

LayerCard ReadKenlayer(const std::string& text, const std::string& name) {
  const KeyValues kv = ParseKeyValues(text, name);
  Expect(kv, "format", "ratchet-kenlayer-1");
  Expect(kv, "units", "psi");
  LayerCard c;
  c.coefficients = {&models::FormOf(models::Model::kKTheta, models::Form::kUnnormalised),
                    {kv.Number("K1"), kv.Number("K2")},
                    models::StressUnit::kPsi,
                    0.0};
  c.poisson_ratio = kv.Number("poisson_ratio");
  c.conversion = kv.Text("conversion");
  return c;
}

LayerCard ReadGtPave(const std::string& text, const std::string& name) {
  const KeyValues kv = ParseKeyValues(text, name);
  Expect(kv, "format", "ratchet-gt-pave-1");
  Expect(kv, "units", "psi");
  LayerCard c;
  const double code = kv.Number("model_code");
  const double k1 = kv.Number("K1"), k2 = kv.Number("K2"), k3 = kv.Number("K3");
  if (code == kGtPaveKTheta) {
    if (k3 != 0.0) throw rio::InputError(name, "model code 2 (k-theta) with K3 != 0");
    c.coefficients = {&models::FormOf(models::Model::kKTheta, models::Form::kUnnormalised),
                      {k1, k2},
                      models::StressUnit::kPsi,
                      0.0};
  } else if (code == kGtPaveUzan) {
    c.coefficients = {&models::FormOf(models::Model::kUzan, models::Form::kUnnormalised),
                      {k1, k2, k3},
                      models::StressUnit::kPsi,
                      0.0};
  } else {
    throw rio::InputError(name, "unknown model code " + kv.Text("model_code"));
  }
  c.poisson_ratio = kv.Number("poisson_ratio");
  c.conversion = kv.Text("conversion");
  auto it = kv.records.find("NLCARD");
  if (it == kv.records.end() || it->second.size() != 5) {
    throw rio::InputError(name, "missing or malformed NLCARD line");
  }
  const std::vector<double> want = {code, k1, k2, k3, c.poisson_ratio};
  for (std::size_t i = 0; i < 5; ++i) {
    double x = 0.0;
    if (!ParseNumber(it->second[i], &x) || x != want[i]) {
      throw rio::InputError(name, "NLCARD field " + std::to_string(i + 1) +
                                      " disagrees with the keys: '" + it->second[i] + "'");
    }
  }
  return c;
}

models::ModelCoefficients ReadMepdgCard(const std::string& text, const std::string& name) {
  const KeyValues kv = ParseKeyValues(text, name);
  Expect(kv, "format", "ratchet-mepdg-1");
  const auto unit = models::ParseStressUnit(kv.Text("units"));
  if (!unit) throw rio::InputError(name, "units: '" + kv.Text("units") + "' is not kPa, MPa or psi");
  return {&models::FormOf(models::Model::kMepdg, models::Form::kNormalised),
          {kv.Number("k1"), kv.Number("k2"), kv.Number("k3")},
          *unit,
          kv.Number("pa")};
}

namespace {

}  // namespace

namespace {

// The card header and the material block.
void ReadCardHead(const rio::YamlNode& root, material::MaterialFile* m) {
  rio::YamlNode card = root.Required("card");
  if (card.IsDefined()) {
    if (card.RequiredString("format") != "ratchet-material-card") card.Error("not a ratchet card");
    card.RequiredInt("version", rio::Range::Between(1, 1));
    card.String("program", "");
    card.String("program_version", "");
    card.String("material_file", "");
    card.Finish();
  }
  rio::YamlNode mat = root.Required("material");
  m->name = mat.RequiredString("name");
  m->source = mat.String("source", "");
  if (mat.Has("poisson_ratio"))
    m->poisson_ratio = material::ReadEstimate(mat.Child("poisson_ratio"));
  mat.Finish();
  if (rio::YamlNode p = root.Child("provenance"); p.IsDefined() && !p.Keys().empty()) {
    m->provenance = material::ReadProvenance(p);
  }
}

// The coefficients list of a card model: names in the catalogue's order.
void ReadCardCoefficients(const rio::YamlNode& n,
                          const models::FormInfo& info,
                          material::ModelEntry* e) {
  const auto coeffs = n.Required("coefficients").Items();
  if (coeffs.size() != info.coefficients.size()) n.Error("wrong number of coefficients");
  for (std::size_t i = 0; i < coeffs.size() && i < info.coefficients.size(); ++i) {
    const rio::YamlNode& c = coeffs[i];
    const std::string cname = c.RequiredString("name");
    if (cname != info.coefficients[i].name)
      c.Error("expected coefficient " + std::string(info.coefficients[i].name));
    if (c.Has("ci95")) c.Child("ci95").AsDoubleList();
    c.String("unit", "");
    c.String("meaning", "");
    e->coefficients.emplace_back(cname, material::ReadEstimate(c));  // value, stderr; Finish
  }
}

// stress_definitions, fit, stress_range, covariance, warnings and provenance of a card model.
void ReadCardFitBlocks(const rio::YamlNode& n, material::ModelEntry* e) {
  if (rio::YamlNode d = n.Child("stress_definitions"); d.IsDefined()) {
    material::ReadStressDefinitions(d, e);
  }
  rio::YamlNode fit = n.Required("fit");
  e->residual_space = fit.String("residual_space", "");
  if (fit.Child("r2").IsDefined()) e->r2 = fit.Double("r2", 0.0);
  if (fit.Child("r2_arithmetic").IsDefined()) e->r2_arithmetic = fit.Double("r2_arithmetic", 0.0);
  if (fit.Child("se_over_sy").IsDefined()) e->se_over_sy = fit.Double("se_over_sy", 0.0);
  if (fit.Child("n_points").IsDefined()) e->n_points = fit.Int("n_points", 0);
  fit.Finish();
  if (rio::YamlNode r = n.Child("stress_range"); r.IsDefined()) {
    e->stress_range = material::ReadStressRange(r);
  }
  for (const auto& row : n.Child("covariance").Items()) e->covariance.push_back(row.AsDoubleList());
  e->warnings = material::ReadStringList(n.Child("warnings"));
  if (rio::YamlNode p = n.Child("provenance"); p.IsDefined()) {
    e->provenance = material::ReadProvenance(p);
  }
}

// One model of the card's models list; nullopt (with the error on n) for a non-catalogue form.
std::optional<material::ModelEntry> ReadCardModel(const rio::YamlNode& n) {
  material::ModelEntry e;
  std::string why;
  const models::FormInfo* info =
      material::ParseFormName(n.RequiredString("model"), n.RequiredString("form"), &why);
  if (info == nullptr) {
    n.Error(why);
    return std::nullopt;
  }
  e.form = info;
  if (n.RequiredString("equation") != info->equation)
    n.Child("equation").Error("equation differs from the catalogue");
  n.String("reference", "");
  n.String("valid", "");
  if (rio::YamlNode u = n.Child("units"); u.IsDefined()) {
    auto units = material::Units::Parse(u.AsString());
    if (!units) u.Error("unknown unit");
    e.units = units;
  }
  rio::YamlNode consts = n.Required("constants");
  for (const std::string& k : consts.Keys()) e.constants[k] = consts.Double(k, 0.0);
  consts.Finish();
  ReadCardCoefficients(n, *info, &e);
  ReadCardFitBlocks(n, &e);
  n.Finish();
  return e;
}

}  // namespace

material::MaterialFile ReadCard(const std::string& text, const std::string& name) {
  rio::YamlFile file = rio::YamlFile::FromString(text, name);
  rio::YamlNode root = file.Root();
  material::MaterialFile m;
  ReadCardHead(root, &m);
  for (const rio::YamlNode& n : root.Required("models").Items()) {
    if (auto e = ReadCardModel(n)) m.models.push_back(std::move(*e));
  }
  if (rio::YamlNode s = root.Child("shakedown"); s.IsDefined())
    m.shakedown = material::ReadShakedown(s);
  root.Finish();
  file.ThrowIfErrors();
  return m;
}

std::vector<CsvModel> ReadCsvExport(const std::string& text, const std::string& name) {
  const rio::CsvTable t = rio::ParseCsv(text, name);
  rio::DiagnosticList d;
  rio::RequireColumns(t, {"material", "model", "form", "coefficient", "value", "stderr", "units",
                          "normalising_stress", "normalising_value"},
                      &d);
  d.ThrowIfAny();
  const int c_mat = t.ColumnIndex("material"), c_model = t.ColumnIndex("model"),
            c_form = t.ColumnIndex("form"), c_units = t.ColumnIndex("units"),
            c_ref = t.ColumnIndex("normalising_stress"), c_refv = t.ColumnIndex("normalising_value");
  const std::vector<double> values = rio::NumericColumn(t, "value", &d);
  std::vector<double> errors;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    double x = models::kNaN;
    const std::string& s = t.rows[r][static_cast<std::size_t>(t.ColumnIndex("stderr"))];
    if (s != "nan") ParseNumber(s, &x);
    errors.push_back(x);
  }
  d.ThrowIfAny();
  std::vector<CsvModel> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    std::string why;
    const models::FormInfo* form = material::ParseFormName(
        row[static_cast<std::size_t>(c_model)], row[static_cast<std::size_t>(c_form)], &why);
    if (form == nullptr) throw rio::InputError({{name, t.lines[r], 0, "column 'model'", why}});
    if (out.empty() || out.back().coefficients.form != form) {
      CsvModel m;
      m.material = row[static_cast<std::size_t>(c_mat)];
      m.coefficients.form = form;
      const std::string& u = row[static_cast<std::size_t>(c_units)];
      if (!u.empty() && u != "P0") {
        auto su = models::ParseStressUnit(u);
        if (!su) throw rio::InputError({{name, t.lines[r], 0, "column 'units'", "unknown unit '" + u + "'"}});
        m.coefficients.unit = su;
      }
      const std::string& rn = row[static_cast<std::size_t>(c_ref)];
      const std::string& rv = row[static_cast<std::size_t>(c_refv)];
      std::istringstream names(rn), vals(rv);
      for (std::string a, b; std::getline(names, a, ';') && std::getline(vals, b, ';');) {
        double x = 0.0;
        if ((a == "eta" || a == "pa") && ParseNumber(b, &x)) m.coefficients.reference = x;
      }
      out.push_back(m);
    }
    out.back().coefficients.values.push_back(values[r]);
    out.back().errors.push_back(errors[r]);
  }
  return out;
}

}  // namespace exporter
