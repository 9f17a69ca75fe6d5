#include "app/formats/export/export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "app/formats/export/card_tree.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/formats/protocol.h"
#include "models/stress_mapping.h"

namespace exporter {

namespace {
struct FormatName {
  Format format;
  std::string_view name;
};
constexpr FormatName kFormats[] = {
    {Format::kCardYaml, "card-yaml"}, {Format::kCardJson, "card-json"},
    {Format::kKenlayer, "kenlayer"},  {Format::kGtPave, "gt-pave"},
    {Format::kMepdg, "mepdg"},        {Format::kDesignModulus, "design-modulus"},
    {Format::kCsv, "csv"},
};
}  // namespace

std::string_view ToString(Format f) {
  for (const auto& n : kFormats) {
    if (n.format == f) return n.name;
  }
  return "?";
}

std::optional<Format> ParseFormat(std::string_view s) {
  for (const auto& n : kFormats) {
    if (n.name == s) return n.format;
  }
  return std::nullopt;
}

std::vector<std::string> FormatNames() {
  std::vector<std::string> v;
  for (const auto& n : kFormats) v.emplace_back(n.name);
  return v;
}

models::ModelCoefficients ToCoefficients(const material::ModelEntry& e) {
  models::ModelCoefficients c;
  c.form = &e.Info();
  c.values = e.Values();
  if (e.units && !e.units->dimensionless) c.unit = e.units->unit;
  for (const char* name : {"eta", "pa"}) {
    auto it = e.constants.find(name);
    if (it != e.constants.end()) c.reference = it->second;
  }
  return c;
}

namespace {

using models::ModelCoefficients;
using models::StressUnit;

// For messages: 6 significant digits.
std::string Short(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string Percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100.0 * x);
  return buf;
}

[[noreturn]] void Bad(const ExportOptions& o, const std::string& message) {
  throw rio::InputError(o.material_path, message);
}

// A resilient model converted into `unit` (DEM units refused: a pavement card needs physical
// stresses).
ModelCoefficients InUnit(const material::ModelEntry& e, StressUnit unit, const ExportOptions& o) {
  const ModelCoefficients c = ToCoefficients(e);
  if (!c.unit) {
    Bad(o,
        "model '" + e.ModelName() + "' is in units of P0 (DEM); a " +
            std::string(ToString(o.format)) +
            " card needs physical units: calibrate with --units and the physical P0");
  }
  return models::ConvertUnits(c, unit);
}

// The refusal for a model fitted in 2D biaxial invariants, exported to a triaxial card.
std::string BiaxialRefusal(const material::ModelEntry& e, const ExportOptions& o) {
  return "model '" + e.ModelName() + "' was fitted in the " + models::kBiaxial2dDefinition +
         "; a " + std::string(ToString(o.format)) + " card is in the " +
         models::kTriaxialDefinition +
         ". The two bulk stresses are not proportional: no exact conversion exists without an "
         "assumption on the out-of-plane stress of the 2D test. Choose one with --stress-mapping "
         "plane-stress|plane-strain|mean-stress (derived in docs/calibration.md, \"Stress "
         "definitions and mappings\")";
}

// A model entry with warnings is exported only with --force; the warnings then go into the
// notes (and from there into the file).
void CheckWarnings(const material::ModelEntry& e, const ExportOptions& o,
                   std::vector<std::string>* notes) {
  if (e.warnings.empty()) return;
  if (!o.force) {
    std::string list;
    for (const auto& w : e.warnings) list += "\n  - " + w;
    Bad(o,
        "model '" + e.ModelName() + "' has " + std::to_string(e.warnings.size()) +
            " unresolved warning(s) in the material file:" + list +
            "\nresolve them (the right --units, the data fixed, the fit redone) or give --force "
            "to export anyway (the warnings are then written into the output)");
  }
  for (const auto& w : e.warnings) {
    notes->push_back("WARNING (exported with --force): model '" + e.ModelName() + "': " + w);
  }
}

// The resilient entries to draw a card from: --model only, or the target model first, then the
// others in file order. `triaxial_only`: the design-program formats, which refuse models fitted
// in 2D invariants (BiaxialRefusal).
std::vector<const material::ModelEntry*> Candidates(const material::MaterialFile& m,
                                                    const ExportOptions& o,
                                                    const std::vector<models::Model>& preferred,
                                                    std::vector<std::string>* notes = nullptr,
                                                    bool triaxial_only = true) {
  std::vector<const material::ModelEntry*> out;
  if (o.model) {
    const material::ModelEntry* e = m.Find(*o.model);
    if (!models::ExportsTake(e->model(), models::kDesignPrograms)) {
      Bad(o, "--model " + e->ModelName() + " is not a resilient-modulus model");
    }
    if (triaxial_only && e->stress_basis != models::StressBasis::kTriaxial) {
      throw models::ConversionRefused(BiaxialRefusal(*e, o));
    }
    out.push_back(e);
    return out;
  }
  for (const models::Model p : preferred) {
    for (const auto& e : m.models) {
      if (e.model() == p) out.push_back(&e);
    }
  }
  for (const auto& e : m.models) {
    if (!models::ExportsTake(e.model(), models::kDesignPrograms)) continue;
    bool seen = false;
    for (auto* x : out) seen = seen || x == &e;
    if (!seen) out.push_back(&e);
  }
  if (out.empty()) Bad(o, "the material file has no resilient-modulus model to export");
  if (triaxial_only) {
    std::vector<const material::ModelEntry*> tri;
    for (auto* e : out) {
      if (e->stress_basis == models::StressBasis::kTriaxial) tri.push_back(e);
    }
    if (tri.empty()) throw models::ConversionRefused(BiaxialRefusal(*out.front(), o));
    out = tri;
  }
  // Models in DEM units (P0) cannot make a physical card; keep them only when nothing else is
  // there (InUnit then says why). Leaving one out is said (a WARNING when it is the format's
  // own model, which another model then replaces).
  std::vector<const material::ModelEntry*> physical;
  for (auto* e : out) {
    if (e->units && !e->units->dimensionless) physical.push_back(e);
  }
  if (notes && !physical.empty()) {
    for (auto* e : out) {
      if (e->units && !e->units->dimensionless) continue;
      const bool own = !preferred.empty() && e->model() == preferred.front();
      notes->push_back(std::string(own ? "WARNING: " : "") + "model '" + e->ModelName() +
                       "' left out: it is in units of P0 (DEM) and a " +
                       std::string(ToString(o.format)) + " card needs physical units" +
                       (own ? "; the card is made from another model of the file (below)" : ""));
    }
  }
  return physical.empty() ? out : physical;
}

// The states an approximation is judged on, in `unit`: a 5 x 5 grid over the entry's stress
// range when it has sigma3 and sigma_d intervals, else every T 307 test sequence (base and
// subgrade tables, cyclic deviator).
std::pair<std::vector<std::pair<double, double>>, std::string> ErrorStates(
    const material::ModelEntry& e, StressUnit unit) {
  std::vector<std::pair<double, double>> s;
  const auto& r = e.stress_range;
  if (r.sigma3 && r.sigma_d && e.units && !e.units->dimensionless) {
    const double f = models::StressFactor(e.units->unit, unit);
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        const double s3 = r.sigma3->min + (r.sigma3->max - r.sigma3->min) * i / 4.0;
        const double sd = r.sigma_d->min + (r.sigma_d->max - r.sigma_d->min) * j / 4.0;
        if (sd > 0.0 && sd + 3.0 * s3 > 0.0) s.emplace_back(f * s3, f * sd);
      }
    }
    if (!s.empty()) return {s, "a 5 x 5 grid over the fitted stress range"};
  }
  for (const char* name : {"t307-base", "t307-subgrade"}) {
    for (const auto& q : records::BuiltInProtocol(name).TestSequences(unit)) {
      s.emplace_back(q.sigma3, q.sigma_cyclic);
    }
  }
  return {s, "the 30 AASHTO T 307 test sequences (base and subgrade tables)"};
}

struct Obtained {
  ModelCoefficients coefficients;       // in the requested unit and form
  const material::ModelEntry* source = nullptr;
  bool exact = true;
  std::string how;                      // one line for the notes and the file
};

// Stress state of the options in `unit`, if given.
std::optional<std::pair<double, double>> State(const ExportOptions& o, StressUnit unit) {
  if (o.sigma3.has_value() != o.sigma_d.has_value()) {
    Bad(o, "give both --sigma3 and --sigma-d (a triaxial stress state), or neither");
  }
  if (!o.sigma3) return std::nullopt;
  const StressUnit from = o.state_units.value_or(unit);
  const double f = models::StressFactor(from, unit);
  if (!(*o.sigma3 >= 0.0) || !(*o.sigma_d > 0.0)) {
    Bad(o,
        "the stress state needs sigma3 >= 0 and sigma_d > 0, got sigma3 = " +
            rio::FormatDouble(*o.sigma3) + ", sigma_d = " + rio::FormatDouble(*o.sigma_d));
  }
  return std::make_pair(*o.sigma3 * f, *o.sigma_d * f);
}

// Whether two entries were fitted to the same data in the same residual space (so that their
// AICc are comparable): same number of points, same space, same stress range.
bool SameData(const material::ModelEntry& a, const material::ModelEntry& b) {
  if (!a.n_points || !b.n_points || *a.n_points != *b.n_points) return false;
  if (a.residual_space.empty() || a.residual_space != b.residual_space) return false;
  if (!a.units || !b.units || a.units->dimensionless != b.units->dimensionless) return false;
  const double f = a.units->dimensionless ? 1.0 : models::StressFactor(b.units->unit, a.units->unit);
  auto same = [f](const std::optional<material::Interval>& x, const std::optional<material::Interval>& y) {
    if (!x || !y) return !x && !y;
    auto close = [](double u, double v) { return std::fabs(u - v) <= 1e-9 * std::max(std::fabs(u), std::fabs(v)); };
    return close(x->min, f * y->min) && close(x->max, f * y->max);
  };
  return same(a.stress_range.sigma3, b.stress_range.sigma3) &&
         same(a.stress_range.sigma_d, b.stress_range.sigma_d);
}

std::string AiccText(const material::ModelEntry& e) {
  const auto a = material::RelativeAicc(e);
  return models::Label(e.Info()) + " (AICc " + (a ? Short(*a) : std::string("n/a")) + ", r2 " +
         (e.r2 ? Short(*e.r2) : std::string("n/a")) + ")";
}

// Of `options` (entries that can be exported), the one to take: the only one, or the lowest
// AICc when all are comparable, else the first (the format's own model first). The reason goes
// into *notes. `all` are every resilient candidate, to name a better-fitting model that the
// format cannot take exactly.
const material::ModelEntry* Choose(const std::vector<const material::ModelEntry*>& options,
                                   const std::vector<const material::ModelEntry*>& all,
                                   const ExportOptions& o,
                                   std::vector<std::string>* notes) {
  const material::ModelEntry* chosen = options.front();
  const std::string by_aicc =
      "the lowest AICc (Akaike's criterion with the small-sample correction, from r2 in the " +
      (chosen->residual_space.empty() ? std::string("?") : chosen->residual_space) +
      " residual space on the same " +
      (chosen->n_points ? std::to_string(*chosen->n_points) : std::string("?")) +
      " points: lower = better fit for its number of coefficients); --model overrides";
  if (o.model) {
    notes->push_back("model: " + models::Label(chosen->Info()) + " (--model)");
    return chosen;
  }
  bool comparable = true;
  for (auto* e : options) comparable = comparable && material::RelativeAicc(*e) && SameData(*e, *chosen);
  if (options.size() > 1) {
    std::string others;
    if (comparable) {
      for (auto* e : options) {
        if (*material::RelativeAicc(*e) < *material::RelativeAicc(*chosen)) chosen = e;
      }
      for (auto* e : options) {
        if (e != chosen) others += (others.empty() ? "" : ", ") + AiccText(*e);
      }
      notes->push_back("model choice: " + AiccText(*chosen) + " over " + others + ": " + by_aicc);
    } else {
      for (auto* e : options) {
        if (e != chosen) others += (others.empty() ? "" : ", ") + models::Label(e->Info());
      }
      notes->push_back("model choice: " + models::Label(chosen->Info()) + " over " + others +
                       ": the format's own model first (their fits are not comparable: different "
                       "data, residual space or no r2); --model overrides");
    }
  } else {
    notes->push_back("model: " + models::Label(chosen->Info()) +
                     " (the only model of the file this card can take)");
  }
  // A better-fitting model the card cannot take exactly.
  if (material::RelativeAicc(*chosen)) {
    for (auto* e : all) {
      bool offered = false;
      for (auto* x : options) offered = offered || x == e;
      if (offered || !material::RelativeAicc(*e) || !SameData(*e, *chosen)) continue;
      if (*material::RelativeAicc(*e) < *material::RelativeAicc(*chosen)) {
        notes->push_back("WARNING: " + AiccText(*e) + " fits the same data better than " +
                         AiccText(*chosen) + ", but a " + std::string(ToString(o.format)) +
                         " card cannot take it exactly; give --model " + e->ModelName() +
                         " with --sigma3 S3 --sigma-d SD for an approximation at a design state, "
                         "or use a format that takes it");
      }
    }
  }
  return chosen;
}

// The material's resilient law as `targets` (tried in order) in `unit`: exactly when some
// candidate allows it (the best by Choose), else approximated at the stated state
// (targets.back()), else refused.
Obtained Obtain(const material::MaterialFile& m,
                const ExportOptions& o,
                const std::vector<const models::FormInfo*>& targets,
                StressUnit unit,
                std::optional<double> reference,
                std::vector<std::string>* notes) {
  std::vector<models::Model> preferred;
  for (const models::FormInfo* t : targets) preferred.push_back(t->model);
  const auto candidates = Candidates(m, o, preferred, notes);
  std::string why;
  std::vector<const material::ModelEntry*> exact;
  std::map<const material::ModelEntry*, const models::FormInfo*> target_of;
  for (const material::ModelEntry* e : candidates) {
    const ModelCoefficients c = InUnit(*e, unit, o);
    for (const models::FormInfo* t : targets) {
      std::string w;
      if (models::CanConvertExactly(c, *t, &w, reference)) {
        exact.push_back(e);
        target_of[e] = t;
        break;
      }
      if (why.empty()) why = w;
    }
  }
  if (!exact.empty()) {
    const material::ModelEntry* e = Choose(exact, candidates, o, notes);
    CheckWarnings(*e, o, notes);
    const models::FormInfo* t = target_of[e];
    Obtained r{models::ConvertModel(InUnit(*e, unit, o), *t, reference), e, true, ""};
    r.how = e->form == t ? "as fitted (" + e->ModelName() + ", " + std::string(t->form_name) + ")"
                         : "exact conversion from " + models::Phrase(e->Info());
    notes->push_back(r.how);
    return r;
  }
  const auto state = State(o, unit);
  const models::FormInfo& target = *targets.back();
  if (!state) {
    throw models::ConversionRefused(
        why + ". Give a stress state (--sigma3 S3 --sigma-d SD) to approximate the " +
        std::string(target.model_name()) + " card there; the approximation error is then printed");
  }
  const material::ModelEntry* e = Choose(candidates, candidates, o, notes);
  CheckWarnings(*e, o, notes);
  const ModelCoefficients c = InUnit(*e, unit, o);
  const models::Approximation a =
      models::ApproximateAt(c, target, state->first, state->second, reference);
  const auto [states, over] = ErrorStates(*e, unit);
  const models::ApproximationError err = models::CompareResilient(c, a.coefficients, states);
  Obtained r{a.coefficients, e, false, ""};
  r.how = "APPROXIMATION of " + models::Phrase(e->Info()) + ": " + a.method +
          "; relative error of M_R over " + over + ": max " + Percent(err.max_relative) +
          " (at sigma3 = " + Short(err.worst_sigma3) + ", sigma_d = " + Short(err.worst_sigma_d) +
          " " + std::string(models::ToString(unit)) + "), rms " + Percent(err.rms_relative);
  notes->push_back(r.how);
  return r;
}

// Sign and plausibility of a design card (in `unit`): a modulus scale <= 0 is refused (the card
// would give M_R <= 0); values outside published ranges are warnings naming their source.
void CheckPlausible(const ModelCoefficients& card, const material::ModelEntry& source,
                    StressUnit unit, const ExportOptions& o, std::vector<std::string>* notes) {
  const models::FormInfo& info = card.Info();
  for (std::size_t i = 0; i < card.values.size(); ++i) {
    if (!std::isfinite(card.values[i])) {
      Bad(o,
          std::string(info.coefficients[i].name) + " = " + rio::FormatDouble(card.values[i]) +
              " is not a finite number: nothing can be exported");
    }
  }
  if (!(card.values[0] > 0.0)) {
    Bad(o,
        std::string(info.coefficients[0].name) + " = " + Short(card.values[0]) +
            " <= 0: the card would give a resilient modulus <= 0 (from " + source.ModelName() +
            "); the fit is not usable in a design program");
  }
  if (models::FamilyOf(card.model()) == models::Family::kMepdgResilient) {
    const double k2 = card.values[1], k3 = card.values[2];
    if (k2 < 0.0 || k3 > 0.0) {
      notes->push_back("WARNING (plausibility): k2 = " + Short(k2) + ", k3 = " + Short(k3) +
                       " outside k2 >= 0, k3 <= 0 (NCHRP 1-37A, Part 2 Ch. 2, generalized model: "
                       "stiffening with bulk stress, softening with shear)");
    }
  }
  if (card.model() == models::Model::kKTheta || card.model() == models::Model::kUzan) {
    const double k2 = card.values[1];
    if (!(k2 > 0.0 && k2 < 1.0)) {
      notes->push_back("WARNING (plausibility): K2 = " + Short(k2) +
                       " outside 0 < K2 < 1, the range of a stress-hardening granular layer in "
                       "KENLAYER's nonlinear model (Huang, Pavement Analysis and Design, Sec. 3.1; "
                       "to be checked against the source)");
    }
  }
  // M_R of the card over the states an approximation is judged on, in MPa.
  const auto [states, over] = ErrorStates(source, unit);
  double lo = 1e300, hi = -1e300;
  for (const auto& [s3, sd] : states) {
    const double mr = models::ResilientModulusAt(card, s3, sd) * models::StressFactor(unit, StressUnit::kMPa);
    lo = std::min(lo, mr);
    hi = std::max(hi, mr);
  }
  if (!states.empty() && (lo < 50.0 || hi > 1000.0)) {
    notes->push_back("WARNING (plausibility): M_R of the card spans " + Short(lo) + " to " +
                     Short(hi) + " MPa over " + over +
                     "; granular bases lie in 50-1000 MPa (range of the ratchet brief, issue 13; "
                     "to be checked against the standard): a unit mix-up, or a subgrade?");
  }
}

// Poisson ratio: --poisson, the material's, or a stress-dependent Poisson model at the state.
std::optional<double> Poisson(const material::MaterialFile& m,
                              const ExportOptions& o,
                              StressUnit unit,
                              std::vector<std::string>* notes) {
  if (o.poisson_ratio) {
    notes->push_back("Poisson ratio " + rio::FormatDouble(*o.poisson_ratio) + " from --poisson");
    return o.poisson_ratio;
  }
  if (m.poisson_ratio) return m.poisson_ratio->value;
  const material::ModelEntry* p = nullptr;
  for (const material::ModelEntry& e : m.models) {
    if (p == nullptr && models::ExportsTake(e.model(), models::kPoissonRatio)) p = &e;
  }
  if (p && p->Info().form == models::Form::kPolynomial && p->units && !p->units->dimensionless) {
    if (auto st = State(o, unit)) {
      const ModelCoefficients c = models::ConvertUnits(ToCoefficients(*p), unit);
      const double nu = models::PolynomialAt(c, st->second);
      notes->push_back("Poisson ratio " + rio::FormatDouble(nu) + " from " + p->ModelName() +
                       " at sigma_d = " + rio::FormatDouble(st->second) + " " +
                       std::string(models::ToString(unit)));
      return nu;
    }
  }
  return std::nullopt;
}

double RequirePoisson(const material::MaterialFile& m,
                      const ExportOptions& o,
                      StressUnit unit,
                      std::vector<std::string>* notes) {
  const auto nu = Poisson(m, o, unit, notes);
  if (!nu) {
    Bad(o, "no Poisson ratio: the material file has no material.poisson_ratio (nor a physical "
           "poisson-poly model with a stress state); give --poisson");
  }
  if (!(*nu > -1.0 && *nu < 0.5))
    Bad(o, "Poisson ratio must be in (-1, 0.5), got " + rio::FormatDouble(*nu));
  return *nu;
}

// "key = value" text with a comment header.
class KeyValueWriter {
 public:
  void Comment(const std::string& s) {
    std::istringstream lines(s);
    for (std::string line; std::getline(lines, line);) out_ << "# " << line << '\n';
  }
  void Put(const std::string& key, const std::string& value) { out_ << key << " = " << value << '\n'; }
  void Put(const std::string& key, double value) { Put(key, rio::FormatDouble(value)); }
  void Text(const std::string& key, const std::string& value) {
    std::string q = "\"";
    for (char c : value) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    Put(key, q + "\"");
  }
  void Raw(const std::string& line) { out_ << line << '\n'; }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

std::string Header(const ExportOptions& o, const char* what) {
  return std::string("ratchet ") + o.program_version + " export --format " +
         std::string(ToString(o.format)) + " of " + o.material_path + "\n" + what;
}

void StressKeys(KeyValueWriter& w, const material::ModelEntry& e);

void CommonKeys(KeyValueWriter& w, const material::MaterialFile& m, const ExportOptions& o,
                const Obtained& r) {
  w.Text("material", m.name);
  w.Text("material_file", o.material_path);
  w.Text("program_version", o.program_version);
  w.Text("source_model", models::Label(r.source->Info()));
  w.Put("conversion", r.exact ? "exact" : "approximate");
  w.Text("conversion_detail", r.how);
  StressKeys(w, *r.source);
}

// The definition the numbers are in (always triaxial here: Candidates refuses the others) and
// the mapping that brought a 2D law there, if any.
void StressKeys(KeyValueWriter& w, const material::ModelEntry& e) {
  w.Text("stress_definition", e.stress_basis == models::StressBasis::kTriaxial
                                  ? models::kTriaxialDefinition
                                  : models::kBiaxial2dDefinition);
  w.Text("stress_mapping", e.stress_mapping.empty() ? "none (fitted in these invariants)"
                                                    : e.stress_mapping);
}

// Every WARNING note as a comment line of the file.
void WarningComments(KeyValueWriter& w, const std::vector<std::string>& notes) {
  for (const std::string& n : notes) {
    if (n.rfind("WARNING", 0) == 0) w.Comment(n);
  }
}

// --- kenlayer ----------------------------------------------------------------------------------

ExportResult Kenlayer(const material::MaterialFile& m, const ExportOptions& o) {
  ExportResult res;
  if (o.units && *o.units != StressUnit::kPsi) {
    Bad(o, "the kenlayer card is in psi (E = K1 theta^K2 with theta and E in psi); drop --units");
  }
  const Obtained r = Obtain(m,
                            o,
                            {&models::FormOf(models::Model::kKTheta, models::Form::kUnnormalised)},
                            StressUnit::kPsi,
                            std::nullopt,
                            &res.notes);
  CheckPlausible(r.coefficients, *r.source, StressUnit::kPsi, o, &res.notes);
  const double nu = RequirePoisson(m, o, StressUnit::kPsi, &res.notes);
  KeyValueWriter w;
  w.Comment(Header(o,
                   "KENLAYER nonlinear granular layer (Huang, Pavement Analysis and Design):\n"
                   "  E = K1 * theta^K2, theta = bulk stress = sigma_d + 3 sigma3, E and theta in psi.\n"
                   "Layout: ratchet's own key = value card (docs/export.md), not a KENLAYER input file:\n"
                   "enter K1, K2 and the Poisson ratio for the layer in KENLAYER's nonlinear-layer\n"
                   "data. Unit weight, K0 and the stress point are layer inputs ratchet does not fit."));
  if (!r.exact) w.Comment("WARNING: " + r.how);
  WarningComments(w, res.notes);
  w.Put("format", "ratchet-kenlayer-1");
  CommonKeys(w, m, o, r);
  w.Put("layer_type", "nonlinear-granular");
  w.Put("units", "psi");
  w.Put("K1", r.coefficients.values[0]);
  w.Put("K2", r.coefficients.values[1]);
  w.Put("poisson_ratio", nu);
  res.text = w.str();
  return res;
}

// --- gt-pave -----------------------------------------------------------------------------------

ExportResult GtPave(const material::MaterialFile& m, const ExportOptions& o) {
  ExportResult res;
  if (o.units && *o.units != StressUnit::kPsi) {
    Bad(o, "the gt-pave card is in pounds and inches (psi); drop --units");
  }
  const Obtained r = Obtain(m,
                            o,
                            {&models::FormOf(models::Model::kKTheta, models::Form::kUnnormalised),
                             &models::FormOf(models::Model::kUzan, models::Form::kUnnormalised)},
                            StressUnit::kPsi,
                            std::nullopt,
                            &res.notes);
  CheckPlausible(r.coefficients, *r.source, StressUnit::kPsi, o, &res.notes);
  const double nu = RequirePoisson(m, o, StressUnit::kPsi, &res.notes);
  const bool kt = r.coefficients.model() == models::Model::kKTheta;
  const double k1 = r.coefficients.values[0], k2 = r.coefficients.values[1];
  const double k3 = kt ? 0.0 : r.coefficients.values[2];
  KeyValueWriter w;
  w.Comment(Header(o,
                   "GT-PAVE nonlinear layer card. Units: pounds and inches (stresses and moduli in psi).\n"
                   "Model codes (ratchet's layout, docs/export.md; check against your GT-PAVE manual):\n"
                   "  2 = k-theta  E = K1 theta^K2            (K3 = 0)\n"
                   "  3 = Uzan     E = K1 theta^K2 sigma_d^K3\n"
                   "theta = sigma_d + 3 sigma3, sigma_d = deviator stress.\n"
                   "Card line: NLCARD model_code K1 K2 K3 poisson_ratio"));
  if (!r.exact) w.Comment("WARNING: " + r.how);
  WarningComments(w, res.notes);
  w.Put("format", "ratchet-gt-pave-1");
  CommonKeys(w, m, o, r);
  w.Put("units", "psi");
  w.Put("model_code", std::to_string(kt ? kGtPaveKTheta : kGtPaveUzan));
  w.Put("K1", k1);
  w.Put("K2", k2);
  w.Put("K3", k3);
  w.Put("poisson_ratio", nu);
  w.Raw("NLCARD " + std::to_string(kt ? kGtPaveKTheta : kGtPaveUzan) + " " + rio::FormatDouble(k1) +
        " " + rio::FormatDouble(k2) + " " + rio::FormatDouble(k3) + " " + rio::FormatDouble(nu));
  res.text = w.str();
  return res;
}

// --- mepdg -------------------------------------------------------------------------------------

ExportResult Mepdg(const material::MaterialFile& m, const ExportOptions& o) {
  ExportResult res;
  // k1, k2, k3 are dimensionless; p_a is written in the output unit (default: the model's).
  const models::FormInfo& mepdg = models::FormOf(models::Model::kMepdg, models::Form::kNormalised);
  const auto candidates = Candidates(m, o, {mepdg.model});
  const StressUnit unit = o.units.value_or(
      candidates.front()->units && !candidates.front()->units->dimensionless
          ? candidates.front()->units->unit
          : StressUnit::kKPa);
  const Obtained r = Obtain(m, o, {&mepdg}, unit, models::AtmosphericPressure(unit), &res.notes);
  CheckPlausible(r.coefficients, *r.source, unit, o, &res.notes);
  KeyValueWriter w;
  w.Comment(Header(o,
                   "MEPDG generalized resilient-modulus model (NCHRP 1-37A, Part 2 Ch. 2):\n"
                   "  M_R = k1 pa (theta/pa)^k2 (tau_oct/pa + 1)^k3\n"
                   "theta = sigma_d + 3 sigma3, tau_oct = sqrt(2)/3 sigma_d, pa = 101.325 kPa = 14.696 psi.\n"
                   "k1, k2, k3 are dimensionless (the same in any unit)."));
  if (!r.exact) w.Comment("WARNING: " + r.how);
  WarningComments(w, res.notes);
  w.Put("format", "ratchet-mepdg-1");
  CommonKeys(w, m, o, r);
  w.Put("units", std::string(models::ToString(unit)));
  w.Put("pa", r.coefficients.reference);
  w.Put("k1", r.coefficients.values[0]);
  w.Put("k2", r.coefficients.values[1]);
  w.Put("k3", r.coefficients.values[2]);
  res.text = w.str();
  return res;
}

// --- design-modulus ------------------------------------------------------------------------------

ExportResult DesignModulus(const material::MaterialFile& m, const ExportOptions& o) {
  ExportResult res;
  const auto candidates = Candidates(m, o, {}, &res.notes);
  const material::ModelEntry* e = Choose(candidates, candidates, o, &res.notes);
  CheckWarnings(*e, o, &res.notes);
  if (!e->units || e->units->dimensionless) {
    Bad(o,
        "model '" + e->ModelName() +
            "' is in units of P0 (DEM); a design modulus needs physical units");
  }
  const StressUnit unit = o.units.value_or(e->units->unit);
  const auto state = State(o, unit);
  if (!state) {
    Bad(o, "design-modulus needs the design stress state: --sigma3 S3 --sigma-d SD (in --state-units, "
           "default the output unit " + std::string(models::ToString(unit)) + ")");
  }
  const ModelCoefficients c = models::ConvertUnits(ToCoefficients(*e), unit);
  CheckPlausible(c, *e, unit, o, &res.notes);
  const double mr = models::ResilientModulusAt(c, state->first, state->second);
  if (!(std::isfinite(mr) && mr > 0.0)) {
    Bad(o, "M_R = " + rio::FormatDouble(mr) + " at the design state: not a usable modulus");
  }
  const double nu = RequirePoisson(m, o, unit, &res.notes);
  res.notes.push_back("M_R = " + rio::FormatDouble(mr) + " " + std::string(models::ToString(unit)) +
                      " from " + e->ModelName() +
                      " at sigma3 = " + rio::FormatDouble(state->first) +
                      ", sigma_d = " + rio::FormatDouble(state->second));
  const auto& rng = e->stress_range;
  if (rng.sigma3 && rng.sigma_d && e->units) {
    const double f = models::StressFactor(e->units->unit, unit);
    if (state->first < f * rng.sigma3->min || state->first > f * rng.sigma3->max ||
        state->second < f * rng.sigma_d->min || state->second > f * rng.sigma_d->max) {
      res.notes.push_back("WARNING: the design state lies outside the stress range the model was "
                          "fitted on (an extrapolation)");
    }
  }
  KeyValueWriter w;
  w.Comment(Header(o,
                   "Representative resilient modulus and Poisson ratio for a layered-elastic layer,\n"
                   "from the fitted model at the design stress state (theta = sigma_d + 3 sigma3)."));
  for (const std::string& n : res.notes) {
    if (n.rfind("WARNING", 0) == 0) w.Comment(n);
  }
  w.Put("format", "ratchet-design-modulus-1");
  w.Text("material", m.name);
  w.Text("material_file", o.material_path);
  w.Text("program_version", o.program_version);
  w.Text("source_model", models::Label(e->Info()));
  StressKeys(w, *e);
  w.Put("units", std::string(models::ToString(unit)));
  w.Put("sigma3", state->first);
  w.Put("sigma_d", state->second);
  w.Put("theta", models::BulkStressTriaxial(state->first, state->second));
  w.Put("tau_oct", models::OctahedralShearTriaxial(state->second));
  w.Put("M_R", mr);
  w.Put("poisson_ratio", nu);
  res.text = w.str();
  return res;
}

// --- card and csv ------------------------------------------------------------------------------

// Entry converted to `unit` (physical entries only), standard errors propagated through the
// conversion by the delta method: with the covariance when the file has one, else per
// coefficient when the conversion's Jacobian is diagonal, else NaN with a warning.
material::ModelEntry ConvertEntry(const material::ModelEntry& e, std::optional<StressUnit> unit) {
  if (!unit || !e.units || e.units->dimensionless || e.units->unit == *unit) return e;
  material::ModelEntry out = e;
  const ModelCoefficients c = ToCoefficients(e);
  const ModelCoefficients cu = models::ConvertUnits(c, *unit);
  const std::size_t p = c.values.size();
  // Jacobian d new_i / d old_j by central differences (the conversions are smooth).
  std::vector<std::vector<double>> jac(p, std::vector<double>(p, 0.0));
  for (std::size_t j = 0; j < p; ++j) {
    ModelCoefficients hi = c, lo = c;
    const double h = 1e-6 * std::max(1e-3, std::fabs(c.values[j]));
    hi.values[j] += h;
    lo.values[j] -= h;
    const auto a = models::ConvertUnits(hi, *unit).values, b = models::ConvertUnits(lo, *unit).values;
    for (std::size_t i = 0; i < p; ++i) jac[i][j] = (a[i] - b[i]) / (2.0 * h);
  }
  for (std::size_t i = 0; i < p; ++i) {
    out.coefficients[i].second.value = cu.values[i];
    double var = 0.0;
    if (!e.covariance.empty()) {
      for (std::size_t a = 0; a < p; ++a) {
        for (std::size_t b = 0; b < p; ++b) var += jac[i][a] * e.covariance[a][b] * jac[i][b];
      }
      out.coefficients[i].second.std_error = std::sqrt(var);
    } else {
      bool zero_offdiag = true;
      for (std::size_t j = 0; j < p; ++j) {
        if (j != i && jac[i][j] != 0.0 && !std::isnan(e.coefficients[j].second.std_error) &&
            e.coefficients[j].second.std_error > 0.0) {
          zero_offdiag = false;
        }
      }
      out.coefficients[i].second.std_error =
          zero_offdiag ? std::fabs(jac[i][i]) * e.coefficients[i].second.std_error
                       : std::numeric_limits<double>::quiet_NaN();
      if (!zero_offdiag) {
        out.warnings.push_back("stderr of " + e.coefficients[i].first + " not converted to " +
                               std::string(models::ToString(*unit)) +
                               ": it depends on other coefficients and the file has no covariance");
      }
    }
  }
  if (!e.covariance.empty()) {
    for (std::size_t i = 0; i < p; ++i) {
      for (std::size_t k = 0; k < p; ++k) {
        double v = 0.0;
        for (std::size_t a = 0; a < p; ++a) {
          for (std::size_t b = 0; b < p; ++b) v += jac[i][a] * e.covariance[a][b] * jac[k][b];
        }
        out.covariance[i][k] = v;
      }
    }
  }
  out.units = material::Units::Of(*unit);
  for (auto& [name, v] : out.constants) {
    if (name == "eta" || name == "pa") v = cu.reference;
  }
  const double f = models::StressFactor(e.units->unit, *unit);
  auto scale = [f](std::optional<material::Interval>& i) {
    if (i) i = material::Interval{i->min * f, i->max * f};
  };
  scale(out.stress_range.sigma3);
  scale(out.stress_range.sigma_d);
  scale(out.stress_range.theta);
  scale(out.stress_range.tau_oct);
  return out;
}

CardNode EstimateNode(const material::Estimate& e) {
  CardNode n = CardNode::Map();
  n.Add("value", CardNode::Number(e.value));
  n.Add("stderr", CardNode::Number(e.std_error));
  return n;
}

CardNode IntervalNode(const material::Interval& i) {
  CardNode n = CardNode::List();
  n.Push(CardNode::Number(i.min));
  n.Push(CardNode::Number(i.max));
  return n;
}

CardNode StringList(const std::vector<std::string>& v) {
  CardNode n = CardNode::List();
  for (const auto& s : v) n.Push(CardNode::String(s));
  return n;
}

// A provenance block of the card: program, version, command, inputs, created.
CardNode ProvenanceNode(const material::Provenance& p) {
  CardNode n = CardNode::Map();
  n.Add("program", CardNode::String(p.program));
  n.Add("version", CardNode::String(p.version));
  n.Add("command", CardNode::String(p.command));
  n.Add("inputs", StringList(p.inputs));
  n.Add("created", CardNode::String(p.created));
  return n;
}

CardNode ModelNode(const material::ModelEntry& e) {
  const models::FormInfo& info = e.Info();
  const ModelCoefficients c = ToCoefficients(e);
  CardNode n = CardNode::Map();
  n.Add("model", CardNode::String(std::string(info.model_name())));
  n.Add("form", CardNode::String(std::string(info.form_name)));
  n.Add("equation", CardNode::String(std::string(info.equation)));
  n.Add("reference", CardNode::String(std::string(info.source)));
  n.Add("valid", CardNode::String(std::string(info.valid)));
  n.Add("units", e.units ? CardNode::String(e.units->ToString()) : CardNode::Null());
  CardNode consts = CardNode::Map();
  for (const auto& [k, v] : e.constants) consts.Add(k, CardNode::Number(v));
  n.Add("constants", consts);
  CardNode coeffs = CardNode::List();
  for (std::size_t i = 0; i < e.coefficients.size(); ++i) {
    CardNode k = CardNode::Map();
    k.Add("name", CardNode::String(e.coefficients[i].first));
    k.Add("value", CardNode::Number(e.coefficients[i].second.value));
    k.Add("stderr", CardNode::Number(e.coefficients[i].second.std_error));
    if (const auto ci = e.Confidence95(i)) k.Add("ci95", IntervalNode(*ci));
    k.Add("unit", CardNode::String(models::CoefficientUnit(c, i)));
    k.Add("meaning", CardNode::String(std::string(info.coefficients[i].meaning)));
    coeffs.Push(k);
  }
  n.Add("coefficients", coeffs);
  if (info.resilient()) {
    CardNode d = CardNode::Map();
    d.Add("basis", CardNode::String(std::string(models::ToString(e.stress_basis))));
    d.Add("theta", CardNode::String(e.theta_definition.empty() ? material::kDefaultThetaDefinition
                                                               : e.theta_definition));
    d.Add("shear", CardNode::String(e.shear_definition.empty() ? material::kDefaultShearDefinition
                                                               : e.shear_definition));
    if (!e.stress_mapping.empty()) d.Add("mapping", CardNode::String(e.stress_mapping));
    n.Add("stress_definitions", d);
  }
  CardNode fit = CardNode::Map();
  fit.Add("residual_space",
          e.residual_space.empty() ? CardNode::Null() : CardNode::String(e.residual_space));
  fit.Add("r2", e.r2 ? CardNode::Number(*e.r2) : CardNode::Null());
  fit.Add("r2_arithmetic", e.r2_arithmetic ? CardNode::Number(*e.r2_arithmetic) : CardNode::Null());
  fit.Add("se_over_sy", e.se_over_sy ? CardNode::Number(*e.se_over_sy) : CardNode::Null());
  fit.Add("n_points", e.n_points ? CardNode::Integer(*e.n_points) : CardNode::Null());
  n.Add("fit", fit);
  CardNode range = CardNode::Map();
  const auto& r = e.stress_range;
  if (r.sigma3) range.Add("sigma3", IntervalNode(*r.sigma3));
  if (r.sigma_d) range.Add("sigma_d", IntervalNode(*r.sigma_d));
  if (r.theta) range.Add("theta", IntervalNode(*r.theta));
  if (r.tau_oct) range.Add("tau_oct", IntervalNode(*r.tau_oct));
  if (r.dsigma) range.Add("dsigma", IntervalNode(*r.dsigma));
  n.Add("stress_range", range);
  if (!e.covariance.empty()) {
    CardNode cov = CardNode::List();
    for (const auto& row : e.covariance) {
      CardNode rn = CardNode::List();
      for (double x : row) rn.Push(CardNode::Number(x));
      cov.Push(rn);
    }
    n.Add("covariance", cov);
  }
  n.Add("warnings", StringList(e.warnings));
  if (e.provenance) n.Add("provenance", ProvenanceNode(*e.provenance));
  return n;
}

CardNode CardTree(const material::MaterialFile& m, const ExportOptions& o,
                  std::vector<std::string>* notes) {
  CardNode root = CardNode::Map();
  CardNode card = CardNode::Map();
  card.Add("format", CardNode::String("ratchet-material-card"));
  card.Add("version", CardNode::Integer(1));
  card.Add("program", CardNode::String("ratchet"));
  card.Add("program_version", CardNode::String(o.program_version));
  card.Add("material_file", CardNode::String(o.material_path));
  root.Add("card", card);
  CardNode mat = CardNode::Map();
  mat.Add("name", CardNode::String(m.name));
  mat.Add("source", CardNode::String(m.source));
  mat.Add("poisson_ratio", m.poisson_ratio ? EstimateNode(*m.poisson_ratio) : CardNode::Null());
  root.Add("material", mat);
  root.Add("provenance", m.provenance ? ProvenanceNode(*m.provenance) : CardNode::Map());
  CardNode list = CardNode::List();
  for (const auto& e : m.models) {
    if (o.units && (!e.units || e.units->dimensionless) && e.Info().needs_units) {
      notes->push_back("model '" + e.ModelName() +
                       "' is in units of P0 and is written unconverted");
    }
    list.Push(ModelNode(ConvertEntry(e, o.units)));
  }
  root.Add("models", list);
  if (m.shakedown) {
    CardNode s = CardNode::Map();
    s.Add("range", CardNode::String(m.shakedown->range));
    s.Add("eps_p_3000", CardNode::Number(m.shakedown->eps_p_3000));
    s.Add("eps_p_5000", CardNode::Number(m.shakedown->eps_p_5000));
    s.Add("criterion", CardNode::String(m.shakedown->criterion));
    root.Add("shakedown", s);
  }
  return root;
}

ExportResult Csv(const material::MaterialFile& m, const ExportOptions& o) {
  ExportResult res;
  std::ostringstream out;
  out << "# ratchet " << o.program_version << " export --format csv of " << o.material_path
      << ": one row per coefficient (docs/export.md)\n";
  out << rio::CsvLine({"material", "model", "form", "coefficient", "value", "stderr",
                       "coefficient_unit", "units", "normalising_stress", "normalising_value",
                       "residual_space", "r2", "n_points", "warnings", "stress_basis",
                       "stress_mapping", "ci95_low", "ci95_high"})
      << '\n';
  for (const auto& raw : m.models) {
    const material::ModelEntry e = ConvertEntry(raw, o.units);
    const ModelCoefficients c = ToCoefficients(e);
    std::string ref_name, ref_value;
    for (const auto& [k, v] : e.constants) {
      if (!ref_name.empty()) ref_name += ';', ref_value += ';';
      ref_name += k;
      ref_value += rio::FormatDouble(v);
    }
    std::string warnings;
    for (const auto& w : e.warnings) {
      if (!warnings.empty()) warnings += "; ";
      warnings += w;
    }
    for (std::size_t i = 0; i < e.coefficients.size(); ++i) {
      out << rio::CsvLine(
                 {m.name,
                  e.ModelName(),
                  std::string(e.Info().form_name),
                  e.coefficients[i].first,
                  rio::FormatDouble(e.coefficients[i].second.value),
                  std::isfinite(e.coefficients[i].second.std_error)
                      ? rio::FormatDouble(e.coefficients[i].second.std_error)
                      : "",  // no stderr: an empty cell, never nan
                  models::CoefficientUnit(c, i),
                  e.units ? e.units->ToString() : "",
                  ref_name,
                  ref_value,
                  e.residual_space,
                  e.r2 ? rio::FormatDouble(*e.r2) : "",
                  e.n_points ? std::to_string(*e.n_points) : "",
                  warnings,
                  e.Info().resilient() ? std::string(models::ToString(e.stress_basis)) : "",
                  e.stress_mapping,
                  e.Confidence95(i) ? rio::FormatDouble(e.Confidence95(i)->min) : "",
                  e.Confidence95(i) ? rio::FormatDouble(e.Confidence95(i)->max) : ""})
          << '\n';
    }
  }
  res.text = out.str();
  return res;
}

}  // namespace

namespace {

// The law of a biaxial-2d entry in the 3D trace under `mapping` (models/stress_mapping.h), with
// the standard errors and covariance propagated through the mapping's Jacobian.
material::ModelEntry MapEntry(const material::ModelEntry& e, const models::StressMapping& mapping) {
  material::ModelEntry out = e;
  std::vector<double> jac;
  const std::vector<double> mapped =
      models::MapBiaxialToTriaxial(e.Info(), e.Values(), mapping, &jac);
  const std::size_t p = mapped.size();
  const bool cov = e.covariance.size() == p;
  for (std::size_t i = 0; i < p; ++i) {
    out.coefficients[i].second.value = mapped[i];
    double var = 0.0;
    bool known = true;
    for (std::size_t a = 0; a < p; ++a) {
      for (std::size_t b = 0; b < p; ++b) {
        const double j = jac[i * p + a] * jac[i * p + b];
        if (j == 0.0) continue;
        double c_ab;
        if (cov) {
          c_ab = e.covariance[a][b];
        } else if (a == b) {
          c_ab = e.coefficients[a].second.std_error * e.coefficients[a].second.std_error;
        } else {
          known = false;  // a cross term without the covariance
          continue;
        }
        var += j * c_ab;
      }
    }
    out.coefficients[i].second.std_error = known ? std::sqrt(var) : std::numeric_limits<double>::quiet_NaN();
  }
  if (cov) {
    for (std::size_t i = 0; i < p; ++i) {
      for (std::size_t k = 0; k < p; ++k) {
        double v = 0.0;
        for (std::size_t a = 0; a < p; ++a) {
          for (std::size_t b = 0; b < p; ++b) v += jac[i * p + a] * e.covariance[a][b] * jac[k * p + b];
        }
        out.covariance[i][k] = v;
      }
    }
  }
  const double c = mapping.TraceFactor();
  if (out.stress_range.theta) {
    out.stress_range.theta = material::Interval{c * out.stress_range.theta->min, c * out.stress_range.theta->max};
  }
  out.stress_basis = models::StressBasis::kTriaxial;
  out.theta_definition = "theta = 3D trace = " + Short(c) +
                         " (sigma1 + sigma2) of the DEM state, taken as sigma_d + 3 sigma3 "
                         "(--stress-mapping " + mapping.Name() + ")";
  out.stress_mapping = mapping.Name() + ": " + mapping.Assumption() + " (docs/calibration.md)";
  return out;
}

// The material as exported: --model checked (and, for the card and csv, the only model written),
// biaxial-2d laws mapped when --stress-mapping is given, and the warnings of the card and csv
// models checked.
material::MaterialFile Prepare(const material::MaterialFile& given, const ExportOptions& o,
                               std::vector<std::string>* notes) {
  material::MaterialFile m = given;
  if (o.model && m.Find(*o.model) == nullptr) {
    std::string have;
    for (const auto& x : m.models) have += (have.empty() ? "" : ", ") + x.ModelName();
    Bad(o,
        "--model " + std::string(models::ToString(*o.model)) +
            ": the material file has no such model (it has: " + have + ")");
  }
  const bool card = o.format == Format::kCardYaml || o.format == Format::kCardJson ||
                    o.format == Format::kCsv;
  if (card && o.model) {
    std::vector<material::ModelEntry> only;
    for (const auto& e : m.models) {
      if (e.model() == *o.model) only.push_back(e);
    }
    m.models = only;
  }
  if (!o.stress_mapping.empty()) {
    const std::optional<double> nu =
        o.poisson_ratio ? o.poisson_ratio
                        : (m.poisson_ratio ? std::optional<double>(m.poisson_ratio->value) : std::nullopt);
    models::StressMapping mapping;
    try {
      mapping = models::ParseStressMapping(o.stress_mapping, nu);
    } catch (const std::invalid_argument& e) {
      Bad(o, e.what());
    }
    int mapped = 0;
    for (auto& e : m.models) {
      if (e.stress_basis == models::StressBasis::kBiaxial2d &&
          models::HasBulkStressTerm(e.model())) {
        e = MapEntry(e, mapping);
        ++mapped;
        notes->push_back("stress mapping: " + e.ModelName() +
                         " mapped from the 2D biaxial invariants, " + e.stress_mapping);
      }
    }
    if (mapped == 0) {
      notes->push_back("--stress-mapping " + o.stress_mapping +
                       ": no model of the file is in the 2D biaxial invariants; nothing mapped");
    }
  }
  if (card) {
    for (const auto& e : m.models) CheckWarnings(e, o, notes);
  }
  return m;
}

ExportResult ExportPrepared(const material::MaterialFile& m, const ExportOptions& o);

}  // namespace

ExportResult Export(const material::MaterialFile& given, const ExportOptions& o) {
  std::vector<std::string> notes;
  const material::MaterialFile m = Prepare(given, o, &notes);
  ExportResult r = ExportPrepared(m, o);
  r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
  if (o.format == Format::kCardYaml) {
    // The header comment of the card carries the WARNING notes too.
    std::string head;
    for (const auto& n : notes) {
      if (n.rfind("WARNING", 0) == 0) head += "# " + n + "\n";
    }
    r.text = head + r.text;
  }
  return r;
}

namespace {

ExportResult ExportPrepared(const material::MaterialFile& m, const ExportOptions& o) {
  switch (o.format) {
    case Format::kCardYaml: {
      ExportResult r;
      r.text = RenderYaml(CardTree(m, o, &r.notes),
                          Header(o, "Material card (docs/export.md). Every coefficient with its unit; "
                                    "the equation and its valid range per model."));
      return r;
    }
    case Format::kCardJson: {
      ExportResult r;
      r.text = RenderJson(CardTree(m, o, &r.notes));
      return r;
    }
    case Format::kKenlayer: return Kenlayer(m, o);
    case Format::kGtPave: return GtPave(m, o);
    case Format::kMepdg: return Mepdg(m, o);
    case Format::kDesignModulus: return DesignModulus(m, o);
    case Format::kCsv: return Csv(m, o);
  }
  throw std::logic_error("unhandled export format");
}

}  // namespace

}  // namespace exporter
