// The catalogue of model names, forms and coefficient names: one table that material files,
// `ratchet calibrate`, `ratchet export` and the coefficient layer (models/coefficients.h) agree on.
//
// A model has one or more *forms* (normalised / unnormalised / ...). A form fixes the equation,
// the coefficient names in their parameter-block order (the order of the p[] arrays of
// models/resilient.h and models/permanent.h) and the constants it needs besides the
// coefficients (the normalising stress eta or p_a, ...). `unit_rule` says how each coefficient's
// value depends on the stress unit:
//   "1"                 dimensionless (unchanged by a change of unit)
//   "stress"            scales like a stress / modulus (k of k-theta, k6 of NCHRP 1-28A)
//   "stress^(1-K2)"     K1 of the unnormalised k-theta form
//   "stress^(1-K2-K3)"  K1 of the unnormalised Uzan form
//   "1/stress", "1/stress^2", "stress^-1" ...  polynomial coefficients in a stress variable
// Spellings are stable: they are the keys of material files (docs/design.md §8.4).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace models {

struct CoefficientInfo {
  std::string_view name;       // key in material files, e.g. "k1"
  std::string_view unit_rule;  // see the header comment
  std::string_view meaning;    // one line for cards and --help
};

struct FormInfo {
  std::string_view model;     // "k-theta", "uzan", "mepdg", ...
  std::string_view form;      // "normalised", "unnormalised", ...
  std::string_view equation;  // plain-text equation as printed on a card
  std::string_view source;    // literature reference
  std::string_view valid;     // stated valid range
  std::vector<CoefficientInfo> coefficients;  // parameter-block order
  std::vector<std::string_view> constants;    // required non-fitted constants, e.g. "eta", "pa"
  std::vector<std::string_view> optional_constants;
  bool resilient = true;       // predicts M_R from (sigma3, sigma_d); false for other laws
  bool needs_units = true;     // a stress unit (kPa, MPa, psi, or P0 for DEM units) is required
};

// clang-format off
inline const std::vector<FormInfo>& ModelCatalog() {
  static const std::vector<FormInfo> kCatalog = {
    {"k-theta", "normalised", "M_R = k (theta/eta)^n",
     "Hicks & Monismith 1971; Garcia-Rojo et al. 2005 Eq. 24", "theta > 0",
     {{"k", "stress", "modulus at theta = eta"}, {"n", "1", "bulk-stress exponent"}},
     {"eta"}, {}, true, true},
    {"k-theta", "unnormalised", "M_R = K1 theta^K2",
     "Hicks & Monismith 1971 (KENLAYER form, Huang 2004)", "theta > 0",
     {{"K1", "stress^(1-K2)", "coefficient, valid only in its unit"},
      {"K2", "1", "bulk-stress exponent"}},
     {}, {}, true, true},
    {"uzan", "normalised", "M_R = k (theta/eta)^n (sigma_d/eta)^m",
     "Uzan 1985; Garcia-Rojo et al. 2005 Eq. 26", "theta > 0, sigma_d > 0",
     {{"k", "stress", "modulus at theta = sigma_d = eta"}, {"n", "1", "bulk-stress exponent"},
      {"m", "1", "deviator-stress exponent"}},
     {"eta"}, {}, true, true},
    {"uzan", "unnormalised", "M_R = K1 theta^K2 sigma_d^K3",
     "Uzan 1985 (GT-PAVE form)", "theta > 0, sigma_d > 0",
     {{"K1", "stress^(1-K2-K3)", "coefficient, valid only in its unit"},
      {"K2", "1", "bulk-stress exponent"}, {"K3", "1", "deviator-stress exponent"}},
     {}, {}, true, true},
    {"uzan", "equal-exponents", "M_R = k (theta sigma_d / eta^2)^n",
     "Uzan 1985 with m = n (Garcia-Rojo et al. 2005, after Eq. 26)", "theta > 0, sigma_d > 0",
     {{"k", "stress", "modulus at theta = sigma_d = eta"}, {"n", "1", "common exponent"}},
     {"eta"}, {}, true, true},
    {"witczak-uzan", "normalised", "M_R = k1 pa (theta/pa)^k2 (tau_oct/pa)^k3",
     "Witczak & Uzan 1988", "theta > 0, tau_oct > 0",
     {{"k1", "1", "modulus at theta = tau_oct = pa, in units of pa"},
      {"k2", "1", "bulk-stress exponent"}, {"k3", "1", "octahedral-shear exponent"}},
     {"pa"}, {}, true, true},
    {"mepdg", "normalised", "M_R = k1 pa (theta/pa)^k2 (tau_oct/pa + 1)^k3",
     "NCHRP 1-37A (2004) Part 2 Ch. 2 (generalized model)", "theta > 0, tau_oct >= 0",
     {{"k1", "1", "modulus at theta = pa, tau_oct = 0, in units of pa"},
      {"k2", "1", "bulk-stress exponent (typically >= 0)"},
      {"k3", "1", "octahedral-shear exponent (typically <= 0)"}},
     {"pa"}, {}, true, true},
    {"nchrp-1-28a", "normalised", "M_R = k1 pa ((theta - 3 k6)/pa)^k2 (tau_oct/pa + k7)^k3",
     "Andrei et al. 2004, NCHRP 1-28A final report", "theta - 3 k6 > 0, tau_oct/pa + k7 > 0",
     {{"k1", "1", "modulus scale, in units of pa"}, {"k2", "1", "bulk-stress exponent"},
      {"k3", "1", "octahedral-shear exponent"}, {"k6", "stress", "bulk-stress shift (<= 0)"},
      {"k7", "1", "shear offset (>= 1)"}},
     {"pa"}, {}, true, true},
    {"poisson-poly", "polynomial", "nu = a + b dsigma + c dsigma^2",
     "Garcia-Rojo et al. 2005 Sec. VII.B (after Ref. 36)", "the dsigma range of the data",
     {{"a", "1", "constant"}, {"b", "1/stress", "linear"}, {"c", "1/stress^2", "quadratic"}},
     {}, {}, false, true},
    {"poisson-poly", "stress-ratio-cubic", "nu = A0 + A1 r + A2 r^2 + A3 r^3, r = sigma_1/sigma_3",
     "Hicks & Monismith 1971", "sigma_3 > 0, over the stress ratios tested",
     {{"A0", "1", "constant"}, {"A1", "1", "linear"}, {"A2", "1", "quadratic"},
      {"A3", "1", "cubic"}},
     {}, {}, false, false},
    {"mr-poly", "polynomial", "M_R = a + b dsigma + c dsigma^2",
     "Garcia-Rojo et al. 2005 Sec. VII.B, Fig. 13", "the dsigma range of the data",
     {{"a", "stress", "constant"}, {"b", "1", "linear"}, {"c", "1/stress", "quadratic"}},
     {}, {}, false, true},
    {"strain-rate", "combined",
     "dgamma/dN = C (P0/k_n)^exp_p0 dsigma^exp_dsigma mu^exp_mu (k_t/k_n)^exp_kt",
     "Garcia-Rojo et al. 2005 Eq. 27 (paper: 1, 3, -2, -0.3)", "ratcheting regime only",
     {{"C", "1", "rate scale"}, {"exp_p0", "1", "exponent of P0/k_n (Eq. 21: 1)"},
      {"exp_dsigma", "1", "exponent of dsigma (Fig. 9b: 3)"},
      {"exp_mu", "1", "exponent of mu (Eq. 22: -2)"},
      {"exp_kt", "1", "exponent of k_t/k_n (Eq. 23: -0.3)"}},
     {}, {}, false, false},
    {"strain-rate", "p0", "dgamma/dN = C (P0/k_n)^exp_p0",
     "Garcia-Rojo et al. 2005 Eq. 21", "ratcheting regime, other parameters fixed",
     {{"C", "1", "rate scale"}, {"exp_p0", "1", "exponent of P0/k_n (paper: 1)"}},
     {}, {}, false, false},
    {"strain-rate", "dsigma", "dgamma/dN = C dsigma^exp_dsigma",
     "Garcia-Rojo et al. 2005 Fig. 9(b)", "ratcheting regime, other parameters fixed",
     {{"C", "1", "rate scale"}, {"exp_dsigma", "1", "exponent of dsigma (paper: 3)"}},
     {}, {}, false, false},
    {"strain-rate", "mu", "dgamma/dN = C mu^exp_mu",
     "Garcia-Rojo et al. 2005 Eq. 22", "mu above the ratcheting onset (paper: 0.05)",
     {{"C", "1", "rate scale"}, {"exp_mu", "1", "exponent of mu (paper: -2)"}},
     {}, {}, false, false},
    {"strain-rate", "kt", "dgamma/dN = C (k_t/k_n)^exp_kt",
     "Garcia-Rojo et al. 2005 Eq. 23", "ratcheting regime, other parameters fixed",
     {{"C", "1", "rate scale"}, {"exp_kt", "1", "exponent of k_t/k_n (paper: -0.3)"}},
     {}, {}, false, false},
    {"power-law", "normalised", "eps_p = A N^b",
     "Monismith et al. 1975; Sweere 1990", "N >= 1",
     {{"A", "1", "permanent strain after the first cycle"}, {"b", "1", "growth exponent"}},
     {}, {}, false, false},
    {"tseng-lytton", "normalised", "eps_p = eps0 exp(-(rho/N)^beta)",
     "Tseng & Lytton 1989; NCHRP 1-37A (2004) Part 3 Ch. 3", "N >= 1, rho > 0, beta > 0",
     {{"eps0", "1", "limiting permanent strain"}, {"rho", "1", "scale, in cycles"},
      {"beta", "1", "shape"}},
     {}, {"eps_r"}, false, false},
  };
  return kCatalog;
}
// clang-format on

// `run-law` forms, "<result>-vs-<factor>": result = C factor^exponent over virtual-lab runs
// (app/calibrate/run_laws.h; the paper's Figs. 7-15). Appended to the catalogue by AllForms().
inline const std::vector<FormInfo>& RunLawForms() {
  // The names of app/calibrate/run_laws.h (tests/app/calibrate/run_laws_test.cc checks that they agree).
  static const std::vector<std::string> kResults = {"strain_rate", "M_R", "M_R_kPa", "zeta",
                                                    "A_H",         "B_L", "B_U"};
  static const std::vector<std::string> kFactors = {"dsigma", "P0_over_kn",     "mu", "kt_over_kn",
                                                    "kn",     "solid_fraction", "t0"};
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> v;
    for (const std::string& r : kResults) {
      for (const std::string& f : kFactors) v.push_back(r + "-vs-" + f);
    }
    return v;
  }();
  static const std::vector<FormInfo> kForms = [] {
    std::vector<FormInfo> v;
    for (const std::string& n : kNames) {
      v.push_back({"run-law", n, "result = C factor^exponent",
                   "Garcia-Rojo et al. 2005 Figs. 7-15 (power laws of run results)",
                   "the runs' factor range",
                   {{"C", "1", "scale, in the result's units (M_R in P0)"},
                    {"exponent", "1", "exponent of the factor"}},
                   {}, {}, false, false});
    }
    return v;
  }();
  return kForms;
}

// The form of `model` named `form`, or nullptr.
inline const FormInfo* FindForm(std::string_view model, std::string_view form) {
  for (const FormInfo& f : ModelCatalog()) {
    if (f.model == model && f.form == form) return &f;
  }
  for (const FormInfo& f : RunLawForms()) {
    if (f.model == model && f.form == form) return &f;
  }
  return nullptr;
}

// The first form listed for `model` (the one used when a material file gives no `form`), or
// nullptr for an unknown model.
inline const FormInfo* DefaultForm(std::string_view model) {
  for (const FormInfo& f : ModelCatalog()) {
    if (f.model == model) return &f;
  }
  if (model == "run-law") return &RunLawForms().front();
  return nullptr;
}

// Distinct model names in catalogue order.
inline std::vector<std::string_view> ModelNames() {
  std::vector<std::string_view> names;
  for (const FormInfo& f : ModelCatalog()) {
    if (names.empty() || names.back() != f.model) names.push_back(f.model);
  }
  names.push_back("run-law");
  return names;
}

// Form names of one model in catalogue order.
inline std::vector<std::string_view> FormNames(std::string_view model) {
  std::vector<std::string_view> names;
  for (const FormInfo& f : ModelCatalog()) {
    if (f.model == model) names.push_back(f.form);
  }
  for (const FormInfo& f : RunLawForms()) {
    if (f.model == model) names.push_back(f.form);
  }
  return names;
}

// --- The resilient models, keyed by an enum ------------------------------------------------
// The models `ratchet calibrate` and `ratchet lab` fit to resilient moduli (calibration/
// resilient_fit.h), one enum for the calibration library, the material file, the exports and
// the CLI. Each is one catalogue form: the names are the catalogue's model names except
// "uzan-equal", which is model "uzan", form "equal-exponents". The coefficient names and the
// normalising stress are those of the form (ResilientForm).
enum class ResilientModel { kKTheta, kUzan, kUzanEqual, kMepdg, kNchrp128a, kWitczakUzan };

struct ResilientModelName {
  ResilientModel model;
  std::string_view name;  // as on the command line: "k-theta", "uzan-equal", ...
  std::string_view catalog_model, catalog_form;
};

// The one string table of ResilientModel, in the order --help and messages list the models.
inline const std::vector<ResilientModelName>& ResilientModelNames() {
  static const std::vector<ResilientModelName> kNames = {
      {ResilientModel::kKTheta, "k-theta", "k-theta", "normalised"},
      {ResilientModel::kUzan, "uzan", "uzan", "normalised"},
      {ResilientModel::kUzanEqual, "uzan-equal", "uzan", "equal-exponents"},
      {ResilientModel::kMepdg, "mepdg", "mepdg", "normalised"},
      {ResilientModel::kNchrp128a, "nchrp-1-28a", "nchrp-1-28a", "normalised"},
      {ResilientModel::kWitczakUzan, "witczak-uzan", "witczak-uzan", "normalised"},
  };
  return kNames;
}

inline const ResilientModelName& NameOf(ResilientModel m) {
  for (const ResilientModelName& n : ResilientModelNames()) {
    if (n.model == m) return n;
  }
  return ResilientModelNames().front();
}

inline std::string_view ToString(ResilientModel m) { return NameOf(m).name; }

// nullopt for a name that is not a resilient model (spellings are exact: "MEPDG" is not one).
inline std::optional<ResilientModel> ResilientModelFromString(std::string_view s) {
  for (const ResilientModelName& n : ResilientModelNames()) {
    if (n.name == s) return n.model;
  }
  return std::nullopt;
}

// The names joined by ", " (for --help and messages).
inline std::string ResilientModelChoices() {
  std::string s;
  for (const ResilientModelName& n : ResilientModelNames()) {
    s += (s.empty() ? "" : ", ") + std::string(n.name);
  }
  return s;
}

// The catalogue form of a resilient model: its coefficients in parameter-block order and its
// normalising stress (constants.front(): "eta" for k-theta and Uzan, "pa" for the MEPDG family).
inline const FormInfo& ResilientForm(ResilientModel m) {
  const ResilientModelName& n = NameOf(m);
  return *FindForm(n.catalog_model, n.catalog_form);
}

// The catalogue model and form of a `ratchet calibrate --model` name: the names are the same
// except "uzan-equal", which is model "uzan", form "equal-exponents". {"", ""} when unknown.
inline std::pair<std::string_view, std::string_view> CatalogFormOf(std::string_view calibrate_name) {
  if (const auto m = ResilientModelFromString(calibrate_name)) {
    return {NameOf(*m).catalog_model, NameOf(*m).catalog_form};
  }
  if (const FormInfo* f = DefaultForm(calibrate_name)) return {f->model, f->form};
  return {"", ""};
}

}  // namespace models
