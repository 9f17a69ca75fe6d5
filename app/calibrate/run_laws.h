// Power laws of a virtual-lab run result against a scene factor, over a set of run directories:
//     result = C factor^exponent
// the form of every law the paper states (García-Rojo, Alonso-Marroquín & Herrmann 2005):
//   strain rate against Delta sigma (Fig. 9b, exponent 3), P0/k_n (Eq. 21, 1), mu (Eq. 22, -2),
//   k_t/k_n (Eq. 23, -0.3); A_H against Delta sigma (Fig. 7, 3); M_R against k_t/k_n (Fig. 15,
//   M_R ~ (k_n/k_t)^0.28, i.e. exponent -0.28); M_R, zeta, B_L, B_U against any factor.
// The fit is calib::FitPowerLaw (log space by default: ln y = ln C + a ln x, exact linear least
// squares; C and a with standard errors, docs/calibration.md).
//
// Which runs count: a run whose result is absent, not finite or not > 0 (a power law needs
// y > 0) is left out with the reason; for the strain rate only runs whose regime is in
// `regimes` count (default: ratcheting, the only regime with a steady rate; docs/scenes.md).
// Every run left out is listed, never silently dropped.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "calibration/power_law.h"
#include "dem/biaxial/rate_trend.h"

namespace app {

enum class RunResult { kStrainRate, kMR, kMRkPa, kZeta, kAH, kBL, kBU };
enum class RunFactor { kDsigma, kP0OverKn, kMu, kKtOverKn, kKn, kSolidFraction, kT0 };

// Names as written in files and on the command line: strain_rate, M_R (units of P0), M_R_kPa,
// zeta, A_H (the measured loop area), B_L, B_U and dsigma, P0_over_kn, mu, kt_over_kn, kn,
// solid_fraction (at the start of cycling), t0 (the loading period). The summary.yaml key each comes from
// is ResultKey / FactorKey (e.g. "permanent.strain_rate", "loading.solid_fraction_start").
const std::vector<std::string>& RunResultNames();
const std::vector<std::string>& RunFactorNames();
// How a name of RunResultNames() or RunFactorNames() reads on a plot (gnuplot's enhanced text,
// where "_x" is a subscript: strain_rate or P0_over_kn as they are would print with their words
// subscripted): {the word for a title, the axis label with its unit}; any other name as it is.
std::pair<std::string, std::string> RunNamePlotLabel(const std::string& name);
std::optional<RunResult> RunResultFromString(const std::string& s);
std::optional<RunFactor> RunFactorFromString(const std::string& s);
std::string ToString(RunResult r);
std::string ToString(RunFactor f);
std::string ResultKey(RunResult r);
std::string FactorKey(RunFactor f);

// The regimes a strain-rate law takes by default.
const std::set<std::string>& DefaultRateRegimes();

struct RunLawOptions {
  std::set<std::string> regimes = DefaultRateRegimes();  // strain rate only
  // Strain rate only: the runs whose regime is `undetermined` because their own trend is not
  // resolved (a significant rate, a measured decay exponent that is neither clearly falling nor
  // clearly growing, M_R > 0) are tested as a group with the runs already counted
  // (biaxial::PoolDecayExponents); when the group is steady they count too. `trend_tolerance`
  // is the regime test's tolerance on the decay exponent (analysis.max_decay_exponent).
  bool pool_trend = false;
  double trend_tolerance = 0.2;
  // Strain rate only: when set, every run's regime is re-derived from its summary (strain rate,
  // decay exponent, M_R) by the lab's regime tests (biaxial::ClassifyRegime) with this
  // analysis.shakedown_rate [1/cycle] and trend_tolerance, instead of the one its scene ran with.
  // The paper's shakedown is "no further accumulation" (a rate not above zero), not an
  // engineering bound: data/sweeps/paper/laws.yaml sets 0 for its rate laws.
  std::optional<double> shakedown_rate;
  double factor_min = 0.0;  // only runs with the factor in [factor_min, factor_max]
  double factor_max = 1e300;
  calib::PowerLawFitOptions fit;
};

struct RunLawPoint {
  std::string dir;
  double factor = 0.0;
  double value = 0.0;
  double stderr_ = 0.0;  // the run's own standard error of the result (0 when it has none)
  std::string regime;
};

struct RunLawFit {
  RunResult result = RunResult::kStrainRate;
  RunFactor factor = RunFactor::kDsigma;
  std::vector<RunLawPoint> used;
  std::vector<std::string> left_out;  // "DIR: why", one per run left out
  // shakedown_rate: "DIR: regime R with shakedown_rate X (summary.yaml: S): why", one per run
  // whose regime the threshold changed.
  std::vector<std::string> reclassified;
  // The fit (parameters "C", "exp_<factor>"), when at least 3 runs count and the factor varies;
  // otherwise `refusal` says why and `fit` is empty.
  std::optional<calib::CurveFitResult> fit;
  std::string refusal;
  // pool_trend: the group test over the runs counted and the undetermined candidates (empty
  // when there was no candidate).
  std::optional<biaxial::PooledTrend> pooled;
};

// One line for the group trend test's outcome: the runs, the common decay exponent, chi2 and
// the verdict ("steady as a group", ...).
std::string Describe(const biaxial::PooledTrend& g);

// Reads each DIR/summary.yaml (a missing or broken summary throws rio::InputError naming the
// file) and fits the law.
RunLawFit FitRunLaw(const std::vector<std::string>& run_dirs,
                    RunResult result,
                    RunFactor factor,
                    const RunLawOptions& options);

}  // namespace app
