// The flags of `ratchet calibrate` (docs/calibration.md) and what the model fits make of them:
// fit options, the residual space, the stress unit, the table format, the regimes that count.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/calibrate/fit_tables.h"
#include "app/formats/lab_table.h"
#include "calibration/curve_fit.h"
#include "calibration/residual_space.h"
#include "models/catalog.h"
#include "models/units.h"

namespace app {

// The flags of `ratchet calibrate`, as given (names of docs/calibration.md).
struct CalibrateOptions {
  std::vector<std::string> inputs;  // table CSVs, run directories or sweep directories
  std::string model;                // --model: a calibrate model name (CalibrateModelNames())
  std::string space;                // --space: "log", "linear" or "" (the model's default)
  std::string units;                // --units: "kPa", "MPa", "psi", "P0" or "" (from the data)
  std::string out;                  // --out: the material file, added to when it exists
  std::string name;                 // --name: material name ("" = the first input's stem)
  std::string loss = "none";        // --loss: none, huber, cauchy
  double loss_scale = 1.0;          // --loss-scale, in residual units (> 0)
  std::string delimiter, decimal;   // table CSVs: column separator and decimal mark
  bool force = false;               // write a fit the identifiability guard refuses
  bool quiet = false;               // no report on stdout
  // strain-rate and run-law: regimes whose strain rate counts besides ratcheting.
  std::vector<std::string> include_regimes;
  bool pool_trend = false;  // run-law, strain rate: the group trend test (RunLawOptions)
  // run-law, strain rate: --shakedown-rate, the runs' regimes re-derived with this threshold
  // [1/cycle] (RunLawOptions::shakedown_rate); unset = the regimes of the summaries.
  std::optional<double> shakedown_rate;
  // run-law: the result, the factor (app/calibrate/run_laws.h) and the factor's range MIN,MAX.
  std::string result, factor;
  std::vector<double> factor_range;
};

// The names --model takes, in the order --help lists them: the resilient models
// (models::ResilientModelNames(), with uzan-equal) and the other catalogue models calibrate fits.
const std::vector<std::string>& CalibrateModelNames();
// The catalogue model of a --model name (uzan-equal is models::Model::kUzan): the one place the
// name is parsed; throws CommandError for a name not in CalibrateModelNames().
models::Model CalibrateModel(const std::string& name);

// The fit options of --force, --loss and --loss-scale.
calib::CurveFitOptions BaseFitOptions(const CalibrateOptions& a);

// --space, or `def` (the model's default) when it is not given.
calib::ResidualSpace SpaceOption(const CalibrateOptions& a, calib::ResidualSpace def);

// --units as a stress unit; nullopt for "" and "P0"; anything else throws CommandError.
std::optional<models::StressUnit> UnitOption(const std::string& units);

// loading.stress_unit of a run; an unknown unit throws rio::InputError naming summary.yaml.
models::StressUnit RunUnit(const RunSummary& r);

// --delimiter and --decimal; a bad one throws CommandError.
records::TableFormat TableFormatOption(const CalibrateOptions& a);

// The regimes whose strain rate counts: ratcheting plus --include-regimes.
std::set<std::string> RateRegimes(const CalibrateOptions& a);

}  // namespace app
