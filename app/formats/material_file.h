// The material file (docs/design.md §8.4): what `ratchet calibrate` and `ratchet lab` write and
// `ratchet export` reads. YAML, read strictly (unknown keys, wrong types and coefficients a model
// does not have are errors naming file:line:col and the key path), written atomically.
//
//   material:
//     name: crushed limestone base
//     source: data/lab/base_t307.csv          # lab records, scene or run directories
//     poisson_ratio: {value: 0.35, stderr: 0.01}   # optional; kenlayer/design-modulus use it
//   provenance:                                # optional when hand-written; the last write
//     program: ratchet
//     version: 0.1.0
//     command: ratchet calibrate ... --model mepdg --units kPa --out m.yaml
//     inputs: [data/lab/base_t307.csv]
//     created: 2026-12-13T08:00:00Z
//   models:
//     mepdg:
//       form: normalised                       # optional, default = first form in models/catalog.h
//       k1: {value: 1100.5, stderr: 12.3}      # coefficient names: models/catalog.h
//       k2: {value: 0.62, stderr: 0.02}
//       k3: {value: -0.11, stderr: 0.03}
//       units: kPa                             # kPa | MPa | psi | P0 (DEM, stresses / P0)
//       pa: 101.325                            # constants the form needs (pa or eta), in `units`
//       residual_space: log                    # log | linear
//       r2: 0.987                              # in residual_space
//       r2_arithmetic: 0.981                   # optional: 1 - SSE/SST of M_R itself
//       se_over_sy: 0.14                       # optional: standard error of estimate / std of M_R
//       n_points: 15
//       warnings: []
//       stress_definitions:                    # optional; defaults below are written when empty
//         basis: triaxial                      # triaxial | biaxial-2d (models/stress_mapping.h)
//         theta: theta = sigma_d + 3 sigma3 (triaxial bulk stress at peak load)
//         shear: tau_oct = sqrt(2)/3 sigma_d
//         mapping: ""                          # set when a biaxial-2d law was mapped (export)
//       stress_range:                          # optional: what the data covered, in `units`
//         sigma3: [20.7, 137.9]
//         sigma_d: [18.6, 248.2]
//         theta: [80.7, 662.0]
//         tau_oct: [8.8, 117.0]
//       covariance: [[...], [...], [...]]      # optional, coefficient order, row-major rows
//       provenance: {program: ratchet, ...}    # optional: the fit that made this entry, in a
//                                              # file of several models (keys as the file's)
//   shakedown:                                 # optional (ratchet lab)
//     range: A                                 # A | B | C
//     eps_p_3000: 1.1e-3
//     eps_p_5000: 1.12e-3
//     criterion: Werkmeister 2001 ...
//
// A coefficient's `stderr` may be omitted (hand-entered or held fixed); it is then NaN.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "models/catalog.h"
#include "models/stress_mapping.h"
#include "models/units.h"

namespace material {

// A number with its standard error (NaN when unknown).
struct Estimate {
  double value = 0.0;
  double std_error = std::numeric_limits<double>::quiet_NaN();
};

// The unit system a model's stresses and moduli are in. `dimensionless` is the DEM's units of P0
// (spelt "P0" in files); otherwise `unit`.
struct Units {
  bool dimensionless = false;
  models::StressUnit unit = models::StressUnit::kKPa;

  static Units Of(models::StressUnit u) { return {false, u}; }
  static Units P0() { return {true, models::StressUnit::kKPa}; }
  std::string ToString() const;  // "kPa", "MPa", "psi", "P0"
  static std::optional<Units> Parse(const std::string& s);
  bool operator==(const Units& o) const {
    return dimensionless == o.dimensionless && (dimensionless || unit == o.unit);
  }
};

// [min, max] of one stress quantity over the data a model was fitted to.
struct Interval {
  double min = 0.0;
  double max = 0.0;
};

struct StressRange {
  std::optional<Interval> sigma3;
  std::optional<Interval> sigma_d;
  std::optional<Interval> theta;
  std::optional<Interval> tau_oct;
  std::optional<Interval> dsigma;  // DEM: deviatoric amplitude in units of P0
  bool empty() const { return !sigma3 && !sigma_d && !theta && !tau_oct && !dsigma; }
};

// Default wording of the stress definitions (docs/design.md §5).
inline constexpr const char* kDefaultThetaDefinition =
    "theta = sigma_d + 3 sigma3 (triaxial bulk stress, compression positive)";
inline constexpr const char* kDefaultShearDefinition = "tau_oct = sqrt(2)/3 sigma_d";

struct Provenance {
  std::string program = "ratchet";
  std::string version;   // app::Version() of the writer
  std::string command;   // command line that produced the file
  std::vector<std::string> inputs;
  std::string created;   // UTC, ISO 8601
};

// One fitted (or hand-entered) model.
struct ModelEntry {
  // The catalogue form (models/catalog.h): which model, which of its forms, the coefficient
  // names. Set by the reader from the names in the file; never null in an entry read or written.
  const models::FormInfo* form = nullptr;
  // Coefficients in the form's parameter-block order, names as in models/catalog.h.
  std::vector<std::pair<std::string, Estimate>> coefficients;
  std::optional<Units> units;                // required unless the form says needs_units = false
  std::map<std::string, double> constants;  // "pa", "eta", "eps_r": in `units`
  std::string residual_space;               // "log" | "linear" | "" (not recorded)
  std::optional<double> r2;             // in residual_space
  std::optional<double> r2_arithmetic;  // 1 - sum (M_R - pred)^2 / sum (M_R - mean)^2
  std::optional<double> se_over_sy;     // sqrt(SSE/(n-p)) / sqrt(SST/(n-1)), arithmetic
  std::optional<long> n_points;
  std::vector<std::string> warnings;
  std::string theta_definition;  // empty: kDefaultThetaDefinition is written
  std::string shear_definition;  // empty: kDefaultShearDefinition is written
  // The invariants the model was fitted in. Read from stress_definitions.basis; a file without
  // it is triaxial unless its theta definition says "2D" (files written before the key existed).
  models::StressBasis stress_basis = models::StressBasis::kTriaxial;
  std::string stress_mapping;  // the mapping applied to a biaxial-2d law ("" = none)
  StressRange stress_range;
  std::vector<std::vector<double>> covariance;  // empty or p x p
  // The fit that made this entry (ratchet calibrate writes it; a file of several models keeps
  // each one's command). Absent: the file's own provenance tells (a lab file, a hand entry).
  std::optional<Provenance> provenance;

  // The coefficient values in parameter-block order (for models/ functions).
  std::vector<double> Values() const;
  // 95 % confidence interval of coefficient i: value +- t(0.975, n - p) stderr (Student t,
  // models/student_t.h); nullopt without a stderr, n_points or with n <= p.
  std::optional<Interval> Confidence95(std::size_t i) const;
  // A coefficient by name; throws std::out_of_range naming it when absent.
  const Estimate& Coefficient(const std::string& name) const;
  double Constant(const std::string& name) const;  // throws std::out_of_range when absent
  const models::FormInfo& Info() const;            // throws std::logic_error when `form` is null
  models::Model model() const { return Info().model; }
  std::string ModelName() const { return std::string(Info().model_name()); }  // "k-theta", ...
};

// Akaike's information criterion with the small-sample correction, up to a constant common to
// every model fitted to the same data in the same residual space:
//   AICc = n ln(1 - r2) + 2k + 2k(k+1)/(n - k - 1)     (RSS = (1 - r2) SST, SST shared)
// (Burnham & Anderson 2002, Eq. 2.2 and Sec. 2.4). nullopt without r2, n_points, residual space,
// or when n <= k + 1.
std::optional<double> RelativeAicc(const ModelEntry& e);

struct Shakedown {
  std::string range;  // "A", "B" or "C"
  double eps_p_3000 = 0.0;
  double eps_p_5000 = 0.0;
  std::string criterion;  // the thresholds used, in words
};

struct MaterialFile {
  std::string name;
  std::string source;
  std::optional<Estimate> poisson_ratio;
  std::optional<Provenance> provenance;
  std::vector<ModelEntry> models;  // in file order; one entry per model name
  std::optional<Shakedown> shakedown;

  const ModelEntry* Find(models::Model model) const;  // nullptr when absent
};

// The catalogue model spelt `model` in a file or a card, or nullopt with *why = "unknown model
// 'x', expected one of: ... (did you mean 'y'?)". The one parser of model names from files.
std::optional<models::Model> ParseModelName(const std::string& model, std::string* why);
// The catalogue form spelt `model`/`form`, or nullptr with *why (an unknown model as above, or
// "model 'k-theta' has no form 'z', expected one of: ...").
const models::FormInfo* ParseFormName(const std::string& model,
                                      const std::string& form,
                                      std::string* why);

// Reads and validates a material file. Throws rio::InputError with every problem found:
// missing or unknown keys, wrong types, unknown model or form, a coefficient the form does not
// have or one it lacks, a missing unit or constant, non-finite numbers, a covariance of the
// wrong shape.
MaterialFile ReadMaterialFile(const std::string& path);
// Same, from text reported under `name` (tests, built-in defaults).
MaterialFile ParseMaterialFile(const std::string& text, const std::string& name);

// The YAML text of a material file (numbers printed so they read back bit-identical; strings
// always double-quoted). Does not validate: see WriteMaterialFile.
std::string FormatMaterialFile(const MaterialFile& m);
// Writes FormatMaterialFile(m) atomically (write to a temporary file, then rename), after
// checking that ReadMaterialFile would accept it; throws std::invalid_argument (with every
// problem) otherwise, and std::runtime_error when the file cannot be written.
void WriteMaterialFile(const std::string& path, const MaterialFile& m);

}  // namespace material
