// The numbers behind `ratchet study convergence` (issue 7; docs/numerics.md): the reference value
// of a result over a ladder of settings (a Richardson extrapolation where the observed order is
// clean, else the finest rung), and the statistics of replicas. Pure functions, no I/O.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace app {

// One rung of a ladder. `h` is the knob's step, a length that goes to 0 at the converged limit:
// dt for the time step, 1/t0 for the loading period (the quasi-static error), 1/N for the number
// of particles. `value` is the result at that rung and `stat_error` its cycle-to-cycle standard
// error (NaN when unknown); a rung whose value is not finite is skipped.
struct Rung {
  double h = 0.0;
  double value = 0.0;
  double stat_error = 0.0;
};

enum class ReferenceKind { kRichardson, kFinest, kNone };
std::string ToString(ReferenceKind k);

struct Reference {
  ReferenceKind kind = ReferenceKind::kNone;
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN for kNone
  // Its statistical error from the rungs' (the finest rung's, or propagated through the
  // extrapolation: hypot(s3 (1 + c), s2 c) with c = 1 / (r^p - 1)).
  double stat_error = std::numeric_limits<double>::quiet_NaN();
  // The observed order p of the three finest rungs (NaN where undefined).
  double order = std::numeric_limits<double>::quiet_NaN();
  std::string why;  // for kFinest: why the extrapolation was not used
};

// Limits of a "clean" observed order (see EstimateReference).
inline constexpr double kMinCleanOrder = 0.5;
inline constexpr double kMaxCleanOrder = 8.0;
inline constexpr double kOrderAgreement = 0.3;  // |p - p'| <= 0.3 max(p, p') with a fourth rung
inline constexpr double kNoiseSigmas = 2.0;     // a difference must exceed 2 combined stderr

// The reference of a ladder (rungs in any order; sorted here by decreasing h).
//
// With f1, f2, f3 the values at the three finest rungs h1 > h2 > h3 in a constant ratio
// r = h1/h2 = h2/h3, the observed order is p = ln((f1 - f2)/(f2 - f3)) / ln r, and if the error
// behaves as C h^p the limit is f3 + (f3 - f2)/(r^p - 1) (Richardson). The order is "clean", and
// the extrapolation is used, when: the ratio is constant (to 1e-6), the two differences have the
// same sign and shrink, p lies in [0.5, 8], the finest difference exceeds kNoiseSigmas combined
// standard errors (it is not noise), and, with a fourth rung, the order of the three coarsest
// agrees within kOrderAgreement. Otherwise the reference is the finest rung's value.
Reference EstimateReference(std::vector<Rung> rungs);

// |value - reference| / |reference| (NaN when either is not finite or the reference is 0).
double RelativeError(double value, double reference);

// Mean and sample standard deviation (n - 1) of the finite values (NaN std under two).
struct Spread {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std_dev = std::numeric_limits<double>::quiet_NaN();
  int n = 0;
};
Spread SampleSpread(const std::vector<double>& values);

}  // namespace app
