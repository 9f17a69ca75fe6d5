#include "dem/biaxial/cycle_analysis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace biaxial {

std::string ToString(Regime r) {
  switch (r) {
    case Regime::kShakedown: return "shakedown";
    case Regime::kRatcheting: return "ratcheting";
    case Regime::kDecaying: return "decaying";
    case Regime::kCollapse: return "collapse";
    case Regime::kUndetermined: return "undetermined";
  }
  return "undetermined";
}

void FillResilient(double eps1_peak,
                   double eps2_peak,
                   double eps1_end,
                   double eps2_end,
                   double dsigma,
                   CycleRecord* r) {
  r->eps1_R = eps1_peak - eps1_end;  // < 0: the sample shrinks back laterally on unloading
  r->eps2_R = eps2_peak - eps2_end;  // > 0: axial strain recovered on unloading
  r->gamma_R = r->eps2_R - r->eps1_R;          // Eq. 13 for the resilient part
  r->M_R = dsigma / r->gamma_R;                // Eq. 14
  r->zeta = -r->eps1_R / r->eps2_R;            // Eq. 15
}

namespace {

// The regime tests of AnalyseSteadyState (see the header), in order; `why` gets the reason.
Regime Classify(const SteadyState& s, const AnalysisDef& def, std::ostringstream* why) {
  const double rate = s.strain_rate.value, se = s.strain_rate.stderr_;
  if (!std::isfinite(rate) || !std::isfinite(se)) {
    *why << "the strain rate could not be measured over cycles " << s.rate_first_cycle << "-"
         << s.rate_last_cycle;
    return Regime::kUndetermined;
  }
  const double tol = def.max_decay_exponent;
  const bool significant = rate > def.shakedown_rate && rate > 2.0 * se;
  const double a = s.trend.decay_exponent.value, sa = s.trend.decay_exponent.stderr_;
  std::ostringstream trend;
  trend << "decay exponent " << a << " +- " << sa << " over cycles " << s.trend.first_cycle << "-"
        << s.trend.last_cycle << " (tolerance " << tol << ")";
  // A growing rate first: a collapsing sample may not recover on unloading (M_R <= 0).
  if (significant && s.trend.fitted && a + 2.0 * sa < -tol) {
    *why << "the strain rate grows (rate ~ N^-alpha, " << trend.str() << ")";
    return Regime::kCollapse;
  }
  if (!(s.M_R.value > 0.0)) {
    *why << "the resilient modulus is not positive (M_R = " << s.M_R.value
         << " P0): no elastic response was measured, so no regime is claimed (was the sample "
            "compressed to equilibrium before cycling?)";
    return Regime::kUndetermined;
  }
  if (rate < -2.0 * se && rate < -def.shakedown_rate) {
    // The permanent strain is still going back (dilation after the post-compaction).
    *why << "the permanent strain decreases (" << rate << " +- " << se
         << " per cycle): no steady state within the run; run more cycles";
    return Regime::kUndetermined;
  }
  if (!significant) {
    *why << "strain rate " << rate << " +- " << se << " per cycle over cycles "
         << s.rate_first_cycle << "-" << s.rate_last_cycle << " is below " << def.shakedown_rate
         << " or not two standard errors above zero";
    return Regime::kShakedown;
  }
  if (!s.trend.fitted) {
    *why << "strain rate " << rate << " +- " << se << " per cycle, but its trend could not be "
         << "measured (" << s.trend.note << ")";
    return Regime::kUndetermined;
  }
  if (a - 2.0 * sa > tol) {
    *why << "the strain rate is still falling (rate ~ N^-alpha, " << trend.str()
         << "): post-compaction is not over, the rate " << rate << " per cycle over cycles "
         << s.rate_first_cycle << "-" << s.rate_last_cycle << " is not a steady rate; run more "
         << "cycles";
    return Regime::kDecaying;
  }
  if (a + 2.0 * sa <= tol && a - 2.0 * sa >= -tol) {
    *why << "constant strain rate " << rate << " +- " << se << " per cycle over cycles "
         << s.rate_first_cycle << "-" << s.rate_last_cycle << " (" << trend.str() << ")";
    return Regime::kRatcheting;
  }
  *why << "strain rate " << rate << " +- " << se << " per cycle, but whether it is steady is not "
       << "resolved (" << trend.str() << "); run more cycles";
  return Regime::kUndetermined;
}

}  // namespace

Regime ClassifyRegime(const SteadyState& s, const AnalysisDef& def, std::string* why) {
  std::ostringstream reason;
  const Regime r = Classify(s, def, &reason);
  if (why != nullptr) *why = reason.str();
  return r;
}

SteadyState AnalyseSteadyState(const std::vector<CycleRecord>& cycles, const AnalysisDef& def) {
  SteadyState s;
  const int n = static_cast<int>(cycles.size());
  const int min_cycles = std::max(3, def.min_steady_cycles);
  if (n < min_cycles + 1) {
    std::ostringstream msg;
    msg << "only " << n << " cycles: at least " << min_cycles + 1 << " are needed for a steady window";
    s.note = msg.str();
    return s;
  }
  // Increments d_N for N = 2..n (gamma_p(1) is measured from the start of cyclic loading, so
  // the first increment is gamma_p(1) itself).
  std::vector<double> d(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    d[static_cast<std::size_t>(i)] =
        cycles[static_cast<std::size_t>(i)].gamma_p -
        (i ? cycles[static_cast<std::size_t>(i - 1)].gamma_p : 0.0);
  }
  const int ref_begin = n - std::max(min_cycles, n / 3);
  const Estimate ref = MeanWithError(std::vector<double>(d.begin() + ref_begin, d.end()));
  double ref_sd = ref.stderr_ * std::sqrt(static_cast<double>(n - ref_begin));
  if (!std::isfinite(ref_sd)) ref_sd = 0;
  // Running-mean window: a cycle starts the steady window when the mean of the increments from
  // it to the end of a window of w cycles is within two standard errors of the reference.
  const int w = std::max(3, std::min(min_cycles, n / 4));
  int first = ref_begin;
  for (int i = 0; i + w <= ref_begin; ++i) {
    double m = 0;
    for (int k = i; k < i + w; ++k) m += d[static_cast<std::size_t>(k)];
    m /= w;
    if (std::fabs(m - ref.value) <= 2.0 * ref_sd / std::sqrt(static_cast<double>(w)) + 1e-300) {
      first = i;
      break;
    }
  }
  // Never start on the first cycle: its increment includes the loading of the first half cycle.
  first = std::max(first, 1);
  if (n - first < min_cycles) first = n - min_cycles;
  s.found = true;
  s.first_cycle = cycles[static_cast<std::size_t>(first)].cycle;
  s.last_cycle = cycles.back().cycle;

  std::vector<double> mr, z, ah;
  std::ostringstream why;
  for (int i = first; i < n; ++i) {
    const CycleRecord& c = cycles[static_cast<std::size_t>(i)];
    mr.push_back(c.M_R);
    z.push_back(c.zeta);
    ah.push_back(c.A_H_loop);
  }
  s.M_R = MeanWithError(mr);
  s.zeta = MeanWithError(z);
  s.A_H_loop = MeanWithError(ah);

  // The rate window (the last third) and the trend window (the last two thirds; never cycle 1,
  // whose increment includes the first loading from the isotropic state).
  std::vector<double> Nr, gr;
  for (int i = ref_begin; i < n; ++i) {
    Nr.push_back(cycles[static_cast<std::size_t>(i)].cycle);
    gr.push_back(cycles[static_cast<std::size_t>(i)].gamma_p);
  }
  s.rate_first_cycle = static_cast<int>(Nr.front());
  s.rate_last_cycle = static_cast<int>(Nr.back());
  s.strain_rate = LinearSlope(Nr, gr);
  std::vector<int> Nt;
  std::vector<double> gt;
  for (int i = std::max(0, n - (2 * n) / 3 - 1); i < n; ++i) {  // from the anchor cycle N_a - 1
    Nt.push_back(cycles[static_cast<std::size_t>(i)].cycle);
    gt.push_back(cycles[static_cast<std::size_t>(i)].gamma_p);
  }
  s.trend = FitRateTrend(Nt, gt);
  s.regime = Classify(s, def, &why);
  s.note = why.str();
  return s;
}

}  // namespace biaxial
