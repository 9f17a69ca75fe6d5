#include "app/formats/material_schema.h"

#include <algorithm>
#include <cmath>

#include "app/formats/material_blocks.h"
#include "app/io/csv.h"
#include "app/io/quoted.h"

namespace material::schema {

namespace {

// --- Writing helpers -------------------------------------------------------------------------

// Always double-quoted (rio::DoubleQuoted), so that no value is re-typed on reading.
std::string Q(const std::string& s) { return rio::DoubleQuoted(s); }

std::string StringList(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Q(v[i]);
  return s + "]";
}

void Line(const std::string& indent, const char* key, const std::string& value, std::string* out) {
  *out += indent + key + ": " + value + "\n";
}

void OpenBlock(const std::string& indent, const char* key, std::string* out) {
  *out += indent + key + ":\n";
}

std::string Number(double v) { return rio::FormatDouble(v); }

template <typename T>
void Optional(const std::string& indent,
              const char* key,
              const std::optional<T>& v,
              std::string* out) {
  if (v) Line(indent, key, Number(static_cast<double>(*v)), out);
}

void NoRead(const rio::YamlNode&, const char*, ModelEntry*) {}

// --- Model entry: reading the form's coefficients, units, constants, covariance --------------

// The first coefficient of a resilient-modulus form is its modulus scale (k, K1, k1: M_R is
// proportional to it), so it must be > 0: a scale <= 0 predicts M_R <= 0 at every stress.
void ReadCoefficients(const rio::YamlNode& n, const char*, ModelEntry* m) {
  const models::FormInfo& info = m->Info();
  for (const models::CoefficientInfo& c : info.coefficients) {
    rio::YamlNode cn = n.Required(std::string(c.name));
    const bool scale = info.resilient() && &c == &info.coefficients.front();
    const rio::Range range = scale ? rio::Range::Positive() : rio::Range::Any();
    m->coefficients.emplace_back(std::string(c.name),
                                 cn.IsDefined() ? ReadEstimate(cn, range) : Estimate{});
  }
}

void ReadUnits(const rio::YamlNode& n, const char* key, ModelEntry* m) {
  rio::YamlNode un = m->Info().needs_units ? n.Required(key) : n.Child(key);
  if (!un.IsDefined()) return;
  const std::string s = un.AsString();
  if (auto u = Units::Parse(s)) {
    m->units = *u;
  } else if (!s.empty()) {
    un.Error("'" + s + "' is not one of: kPa, MPa, psi, P0");
  }
  // p_a is the atmospheric pressure (NCHRP 1-37A), a physical stress: a form normalised by it
  // has no meaning in DEM units, whatever number `pa` holds. (eta of k-theta and Uzan is any
  // normalising stress, so those may be in P0.)
  const auto& constants = m->Info().constants;
  const bool by_pa = std::find(constants.begin(), constants.end(), "pa") != constants.end();
  if (m->units && m->units->dimensionless && by_pa) {
    un.Error("'P0' (DEM units) cannot hold the atmospheric pressure pa of the " + m->ModelName() +
             " model (101.325 kPa, not a multiple of a DEM's P0): give kPa, MPa or psi, and "
             "calibrate DEM runs with their physical P0");
  }
}

void ReadConstants(const rio::YamlNode& n, const char*, ModelEntry* m) {
  const models::FormInfo& info = m->Info();
  for (auto c : info.constants) {
    m->constants[std::string(c)] = n.RequiredDouble(std::string(c), rio::Range::Positive());
  }
  for (auto c : info.optional_constants) {
    if (n.Has(std::string(c))) {
      m->constants[std::string(c)] = n.Double(std::string(c), 0.0, rio::Range::Positive());
    }
  }
}

// covariance: p rows of p numbers (p coefficients).
void ReadCovariance(const rio::YamlNode& n, const char* key, ModelEntry* m) {
  rio::YamlNode cov = n.Child(key);
  if (!cov.IsDefined()) return;
  const std::size_t p = m->Info().coefficients.size();
  const std::vector<rio::YamlNode> rows = cov.Items();
  if (cov.IsSequence() && rows.size() != p) {
    cov.Error("expected " + std::to_string(p) + " rows (one per coefficient), got " +
              std::to_string(rows.size()));
  }
  for (const rio::YamlNode& row : rows) {
    std::vector<double> r = row.AsDoubleList();
    if (r.size() != p) {
      row.Error("expected " + std::to_string(p) + " numbers, got " + std::to_string(r.size()));
    }
    m->covariance.push_back(std::move(r));
  }
}

void WriteCovariance(const ModelEntry& e,
                     const char* key,
                     const std::string& indent,
                     std::string* out) {
  if (e.covariance.empty()) return;
  OpenBlock(indent, key, out);
  for (const auto& row : e.covariance) {
    *out += indent + "  - [";
    for (std::size_t j = 0; j < row.size(); ++j) *out += (j ? ", " : "") + Number(row[j]);
    *out += "]\n";
  }
}

// stress_definitions: always for a resilient model (the defaults when empty); for another only
// when it records a definition.
void WriteStressDefinitions(const ModelEntry& e,
                            const char* key,
                            const std::string& indent,
                            std::string* out) {
  if (!e.Info().resilient() && e.theta_definition.empty() && e.shear_definition.empty()) return;
  OpenBlock(indent, key, out);
  WriteKeys(e, StressDefinitionKeys(), indent + "  ", out);
}

void WriteInterval(const std::optional<Interval>& i,
                   const char* key,
                   const std::string& indent,
                   std::string* out) {
  if (!i) return;
  std::string value = "[";
  value += Number(i->min);
  value += ", ";
  value += Number(i->max);
  value += "]";
  Line(indent, key, value, out);
}

}  // namespace

std::optional<ModelEntry> ReadModelEntry(const rio::YamlNode& n, const std::string& name) {
  std::string why;
  const std::optional<models::Model> model = ParseModelName(name, &why);
  if (!model) {
    n.Error(why);
    return std::nullopt;
  }
  ModelEntry m;
  const models::FormInfo* def = &models::DefaultForm(*model);
  m.form = def;
  if (!n.IsMap()) {
    n.Error("expected a map of coefficients and fit details");
    return m;
  }
  std::vector<std::string> forms;
  for (auto f : models::FormNames(*model)) forms.emplace_back(f);
  const models::FormInfo* info =
      models::FindForm(*model,
                       n.Enum(ModelKeys().front().name,  // "form", the first row
                              std::string(def->form_name),
                              forms));
  m.form = info != nullptr ? info : def;  // an unknown form is reported; read on with the default
  ReadKeys(n, ModelKeys(), &m);
  n.Finish();
  return m;
}

std::string EstimateText(const Estimate& e) {
  const std::vector<std::string>& k = EstimateKeys();
  std::string s = "{" + k[0] + ": " + Number(e.value);
  if (!std::isnan(e.std_error)) s += ", " + k[1] + ": " + Number(e.std_error);
  return s + "}";
}

// --- The lists -------------------------------------------------------------------------------

const std::vector<std::string>& EstimateKeys() {
  static const std::vector<std::string> k = {"value", "stderr"};
  return k;
}

const std::vector<Key<MaterialFile>>& RootKeys() {
  static const std::vector<Key<MaterialFile>> k = {
      {"material",
       [](const rio::YamlNode& n, const char* key, MaterialFile* m) {
         rio::YamlNode mat = n.Required(key);
         if (!mat.IsDefined()) return;
         ReadKeys(mat, MaterialKeys(), m);
         mat.Finish();
       },
       [](const MaterialFile& m, const char* key, const std::string& indent, std::string* out) {
         OpenBlock(indent, key, out);
         WriteKeys(m, MaterialKeys(), indent + "  ", out);
       },
       "name, source and Poisson ratio of the material"},
      {"provenance",
       [](const rio::YamlNode& n, const char* key, MaterialFile* m) {
         if (rio::YamlNode p = n.Child(key); p.IsDefined()) m->provenance = ReadProvenance(p);
       },
       [](const MaterialFile& m, const char* key, const std::string& indent, std::string* out) {
         if (!m.provenance) return;
         OpenBlock(indent, key, out);
         WriteKeys(*m.provenance, ProvenanceKeys(), indent + "  ", out);
       },
       "what wrote the file (optional when hand-written)"},
      {"models",
       [](const rio::YamlNode& n, const char* key, MaterialFile* m) {
         rio::YamlNode models_node = n.Required(key);
         if (!models_node.IsDefined()) return;
         if (!models_node.IsMap()) {
           models_node.Error("expected a map of model name -> coefficients");
           return;
         }
         const std::vector<std::string> keys = models_node.Keys();
         if (keys.empty()) models_node.Error("no models");
         for (const std::string& name : keys) {
           if (std::optional<ModelEntry> e = ReadModelEntry(models_node.Child(name), name)) {
             m->models.push_back(std::move(*e));
           }
         }
         models_node.Finish();  // duplicate model names
       },
       [](const MaterialFile& m, const char* key, const std::string& indent, std::string* out) {
         OpenBlock(indent, key, out);
         for (const ModelEntry& e : m.models) {
           OpenBlock(indent + "  ", std::string(e.Info().model_name()).c_str(), out);
           WriteKeys(e, ModelKeys(), indent + "    ", out);
         }
       },
       "one entry per catalogue model name (models/catalog.h), in file order"},
      {"shakedown",
       [](const rio::YamlNode& n, const char* key, MaterialFile* m) {
         if (rio::YamlNode s = n.Child(key); s.IsDefined()) m->shakedown = ReadShakedown(s);
       },
       [](const MaterialFile& m, const char* key, const std::string& indent, std::string* out) {
         if (!m.shakedown) return;
         OpenBlock(indent, key, out);
         WriteKeys(*m.shakedown, ShakedownKeys(), indent + "  ", out);
       },
       "the shakedown range (ratchet lab; optional)"},
  };
  return k;
}

const std::vector<Key<MaterialFile>>& MaterialKeys() {
  static const std::vector<Key<MaterialFile>> k = {
      {"name",
       [](const rio::YamlNode& n, const char* key, MaterialFile* m) {
         m->name = n.RequiredString(key);
       },
       [](const MaterialFile& m, const char* key, const std::string& indent, std::string* out) {
         Line(indent, key, Q(m.name), out);
       },
       "the material's name"},
      {"source",
       [](const rio::YamlNode& n, const char* key, MaterialFile* m) {
         m->source = n.String(key, "");
       },
       [](const MaterialFile& m, const char* key, const std::string& indent, std::string* out) {
         Line(indent, key, Q(m.source), out);
       },
       "what the models were fitted to: lab records, scene or run directories"},
      {"poisson_ratio",
       [](const rio::YamlNode& n, const char* key, MaterialFile* m) {
         rio::YamlNode nu = n.Child(key);
         if (!nu.IsDefined()) return;
         m->poisson_ratio = ReadEstimate(nu);
         if (!(m->poisson_ratio->value > -1.0 && m->poisson_ratio->value < 0.5)) {
           nu.Error("Poisson ratio must be in (-1, 0.5), got " + Number(m->poisson_ratio->value));
         }
       },
       [](const MaterialFile& m, const char* key, const std::string& indent, std::string* out) {
         if (m.poisson_ratio) Line(indent, key, EstimateText(*m.poisson_ratio), out);
       },
       "an estimate in (-1, 0.5) (optional; kenlayer and design-modulus use it)"},
  };
  return k;
}

const std::vector<Key<Provenance>>& ProvenanceKeys() {
  using P = Provenance;
  static const std::vector<Key<P>> k = {
      {"program",
       [](const rio::YamlNode& n, const char* key, P* p) {
         p->program = n.String(key, p->program);
       },
       [](const P& p, const char* key, const std::string& indent, std::string* out) {
         Line(indent, key, Q(p.program), out);
       },
       "ratchet"},
      {"version",
       [](const rio::YamlNode& n, const char* key, P* p) { p->version = n.String(key, ""); },
       [](const P& p, const char* key, const std::string& indent, std::string* out) {
         Line(indent, key, Q(p.version), out);
       },
       "the writer's version"},
      {"command",
       [](const rio::YamlNode& n, const char* key, P* p) { p->command = n.String(key, ""); },
       [](const P& p, const char* key, const std::string& indent, std::string* out) {
         Line(indent, key, Q(p.command), out);
       },
       "the command line that wrote the file"},
      {"inputs",
       [](const rio::YamlNode& n, const char* key, P* p) {
         if (n.Has(key)) p->inputs = ReadStringList(n.Child(key));
       },
       [](const P& p, const char* key, const std::string& indent, std::string* out) {
         Line(indent, key, StringList(p.inputs), out);
       },
       "the files read"},
      {"created",
       [](const rio::YamlNode& n, const char* key, P* p) { p->created = n.String(key, ""); },
       [](const P& p, const char* key, const std::string& indent, std::string* out) {
         Line(indent, key, Q(p.created), out);
       },
       "UTC, ISO 8601"},
  };
  return k;
}

const std::vector<Key<ModelEntry>>& ModelKeys() {
  using E = ModelEntry;
  using N = const rio::YamlNode&;
  using S = const std::string&;
  static const std::vector<Key<E>> k = {
      {"form",
       NoRead,  // read first, by ReadModelEntry: the form decides the other keys
       [](const E& e, const char* key, S indent, std::string* out) {
         Line(indent, key, std::string(e.Info().form_name), out);
       },
       "the catalogue form (optional on reading: the model's first form)"},
      {"<coefficients>",
       ReadCoefficients,
       [](const E& e, const char*, S indent, std::string* out) {
         for (const auto& [name, est] : e.coefficients)
           Line(indent, name.c_str(), EstimateText(est), out);
       },
       "one estimate per coefficient of the form, in its order",
       KeyKind::kFormCoefficients},
      {"units",
       ReadUnits,
       [](const E& e, const char* key, S indent, std::string* out) {
         if (e.units) Line(indent, key, e.units->ToString(), out);
       },
       "kPa | MPa | psi | P0 (required unless the form is dimensionless)"},
      {"<constants>",
       ReadConstants,
       [](const E& e, const char*, S indent, std::string* out) {
         for (const auto& [name, v] : e.constants) Line(indent, name.c_str(), Number(v), out);
       },
       "the constants the form needs (pa, eta, eps_r), in `units`",
       KeyKind::kFormConstants},
      {"residual_space",
       [](N n, const char* key, E* e) {
         e->residual_space = n.Enum(key, "", {"log", "linear"});
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (!e.residual_space.empty()) Line(indent, key, e.residual_space, out);
       },
       "log | linear: where r2 was computed"},
      {"r2",
       [](N n, const char* key, E* e) {
         if (n.Has(key)) e->r2 = n.Double(key, 0.0, rio::Range::Between(-1e300, 1.0));
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         Optional(indent, key, e.r2, out);
       },
       "coefficient of determination in residual_space"},
      {"r2_arithmetic",
       [](N n, const char* key, E* e) {
         if (n.Has(key)) e->r2_arithmetic = n.Double(key, 0.0, rio::Range::Between(-1e300, 1.0));
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         Optional(indent, key, e.r2_arithmetic, out);
       },
       "1 - SSE/SST of M_R itself (optional)"},
      {"se_over_sy",
       [](N n, const char* key, E* e) {
         if (n.Has(key)) e->se_over_sy = n.Double(key, 0.0, rio::Range::AtLeast(0.0));
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         Optional(indent, key, e.se_over_sy, out);
       },
       "standard error of estimate over the standard deviation of M_R (optional)"},
      {"n_points",
       [](N n, const char* key, E* e) {
         if (n.Has(key)) e->n_points = n.Int(key, 0, rio::Range::AtLeast(0));
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (e.n_points) Line(indent, key, std::to_string(*e.n_points), out);
       },
       "observations fitted"},
      {"warnings",
       [](N n, const char* key, E* e) {
         if (n.Has(key)) e->warnings = ReadStringList(n.Child(key));
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         Line(indent, key, StringList(e.warnings), out);
       },
       "forced refusals, held exponents, magnitude checks"},
      {"stress_definitions",
       [](N n, const char* key, E* e) {
         if (rio::YamlNode d = n.Child(key); d.IsDefined()) ReadStressDefinitions(d, e);
       },
       WriteStressDefinitions,
       "the invariants the model was fitted in"},
      {"stress_range",
       [](N n, const char* key, E* e) {
         if (rio::YamlNode r = n.Child(key); r.IsDefined()) e->stress_range = ReadStressRange(r);
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (e.stress_range.empty()) return;
         OpenBlock(indent, key, out);
         WriteKeys(e.stress_range, StressRangeKeys(), indent + "  ", out);
       },
       "what the data covered, in `units`"},
      {"covariance", ReadCovariance, WriteCovariance, "p x p rows in coefficient order (optional)"},
      {"provenance",
       [](N n, const char* key, E* e) {
         if (rio::YamlNode p = n.Child(key); p.IsDefined()) e->provenance = ReadProvenance(p);
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (!e.provenance) return;
         OpenBlock(indent, key, out);
         WriteKeys(*e.provenance, ProvenanceKeys(), indent + "  ", out);
       },
       "the fit that made this entry, in a file of several models (optional)"},
  };
  return k;
}

const std::vector<Key<ModelEntry>>& StressDefinitionKeys() {
  using E = ModelEntry;
  using N = const rio::YamlNode&;
  using S = const std::string&;
  // Written: basis always and theta, shear with their defaults for a resilient model; for
  // another model only the definitions it records.
  static const std::vector<Key<E>> k = {
      {"basis",
       [](N d, const char* key, E* e) {
         const std::string basis = d.Enum(key, "", {"triaxial", "biaxial-2d"});
         if (!basis.empty()) e->stress_basis = *models::ParseStressBasis(basis);
       },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (e.Info().resilient())
           Line(indent, key, std::string(models::ToString(e.stress_basis)), out);
       },
       "triaxial | biaxial-2d (absent: biaxial-2d when theta says 2D, files before the key)"},
      {"theta",
       [](N d, const char* key, E* e) { e->theta_definition = d.String(key, ""); },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (e.Info().resilient()) {
           Line(indent,
                key,
                Q(e.theta_definition.empty() ? kDefaultThetaDefinition : e.theta_definition),
                out);
         } else if (!e.theta_definition.empty()) {
           Line(indent, key, Q(e.theta_definition), out);
         }
       },
       "the bulk stress in words"},
      {"shear",
       [](N d, const char* key, E* e) { e->shear_definition = d.String(key, ""); },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (e.Info().resilient()) {
           Line(indent,
                key,
                Q(e.shear_definition.empty() ? kDefaultShearDefinition : e.shear_definition),
                out);
         } else if (!e.shear_definition.empty()) {
           Line(indent, key, Q(e.shear_definition), out);
         }
       },
       "the shear stress in words"},
      {"mapping",
       [](N d, const char* key, E* e) { e->stress_mapping = d.String(key, ""); },
       [](const E& e, const char* key, S indent, std::string* out) {
         if (e.Info().resilient() && !e.stress_mapping.empty())
           Line(indent, key, Q(e.stress_mapping), out);
       },
       "the mapping applied to a biaxial-2d law (export --stress-mapping)"},
  };
  return k;
}

const std::vector<Key<StressRange>>& StressRangeKeys() {
  using R = StressRange;
  using N = const rio::YamlNode&;
  using S = const std::string&;
  static const std::vector<Key<R>> k = {
      {"sigma3",
       [](N r, const char* key, R* s) { s->sigma3 = ReadInterval(r, key); },
       [](const R& s, const char* key, S indent, std::string* out) {
         WriteInterval(s.sigma3, key, indent, out);
       },
       "[min, max] confining stress"},
      {"sigma_d",
       [](N r, const char* key, R* s) { s->sigma_d = ReadInterval(r, key); },
       [](const R& s, const char* key, S indent, std::string* out) {
         WriteInterval(s.sigma_d, key, indent, out);
       },
       "[min, max] deviator stress"},
      {"theta",
       [](N r, const char* key, R* s) { s->theta = ReadInterval(r, key); },
       [](const R& s, const char* key, S indent, std::string* out) {
         WriteInterval(s.theta, key, indent, out);
       },
       "[min, max] bulk stress"},
      {"tau_oct",
       [](N r, const char* key, R* s) { s->tau_oct = ReadInterval(r, key); },
       [](const R& s, const char* key, S indent, std::string* out) {
         WriteInterval(s.tau_oct, key, indent, out);
       },
       "[min, max] octahedral shear stress"},
      {"dsigma",
       [](N r, const char* key, R* s) { s->dsigma = ReadInterval(r, key); },
       [](const R& s, const char* key, S indent, std::string* out) {
         WriteInterval(s.dsigma, key, indent, out);
       },
       "[min, max] DEM deviatoric amplitude [P0]"},
  };
  return k;
}

const std::vector<Key<Shakedown>>& ShakedownKeys() {
  using D = Shakedown;
  using N = const rio::YamlNode&;
  using S = const std::string&;
  static const std::vector<Key<D>> k = {
      {"range",
       [](N s, const char* key, D* d) {
         d->range = s.Enum(key, "", {"A", "B", "C"});
         if (d->range.empty()) s.Required(key);
       },
       [](const D& d, const char* key, S indent, std::string* out) {
         Line(indent, key, d.range, out);
       },
       "A | B | C (Werkmeister 2001)"},
      {"eps_p_3000",
       [](N s, const char* key, D* d) { d->eps_p_3000 = s.RequiredDouble(key); },
       [](const D& d, const char* key, S indent, std::string* out) {
         Line(indent, key, Number(d.eps_p_3000), out);
       },
       "permanent strain after 3000 cycles"},
      {"eps_p_5000",
       [](N s, const char* key, D* d) { d->eps_p_5000 = s.RequiredDouble(key); },
       [](const D& d, const char* key, S indent, std::string* out) {
         Line(indent, key, Number(d.eps_p_5000), out);
       },
       "permanent strain after 5000 cycles"},
      {"criterion",
       [](N s, const char* key, D* d) { d->criterion = s.String(key, ""); },
       [](const D& d, const char* key, S indent, std::string* out) {
         Line(indent, key, Q(d.criterion), out);
       },
       "the thresholds used, in words"},
  };
  return k;
}

}  // namespace material::schema
