#include "dem/lab/cycle_analysis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lab {

std::string ToString(Regime r) {
  switch (r) {
    case Regime::kShakedown: return "shakedown";
    case Regime::kRatcheting: return "ratcheting";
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

Estimate LinearSlope(const std::vector<double>& x, const std::vector<double>& y) {
  Estimate e;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 3) return e;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0) return e;
  const double b = sxy / sxx;
  const double a = my - b * mx;
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double res = y[i] - a - b * x[i];
    ss += res * res;
  }
  e.value = b;
  e.stderr_ = std::sqrt(ss / static_cast<double>(n - 2) / sxx);
  return e;
}

Estimate MeanWithError(const std::vector<double>& v) {
  Estimate e;
  if (v.empty()) return e;
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  e.value = m;
  if (v.size() < 2) return e;
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  e.stderr_ = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return e;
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

  std::vector<double> N, g, mr, z, ah;
  for (int i = first; i < n; ++i) {
    const CycleRecord& c = cycles[static_cast<std::size_t>(i)];
    N.push_back(c.cycle);
    g.push_back(c.gamma_p);
    mr.push_back(c.M_R);
    z.push_back(c.zeta);
    ah.push_back(c.A_H_loop);
  }
  s.strain_rate = LinearSlope(N, g);
  s.M_R = MeanWithError(mr);
  s.zeta = MeanWithError(z);
  s.A_H_loop = MeanWithError(ah);

  std::ostringstream why;
  const double rate = s.strain_rate.value, se = s.strain_rate.stderr_;
  // Collapse: the rate does not settle but grows over the window.
  bool collapse = false;
  if (static_cast<int>(N.size()) >= 2 * 3) {
    const std::size_t h = N.size() / 2;
    const Estimate a = LinearSlope({N.begin(), N.begin() + static_cast<long>(h)},
                                   {g.begin(), g.begin() + static_cast<long>(h)});
    const Estimate b = LinearSlope({N.begin() + static_cast<long>(h), N.end()},
                                   {g.begin() + static_cast<long>(h), g.end()});
    const double comb = std::hypot(a.stderr_, b.stderr_);
    if (std::isfinite(comb) && b.value > 1.5 * a.value && b.value - a.value > 4.0 * comb &&
        b.value > def.shakedown_rate) {
      collapse = true;
      why << "the strain rate grows across the window (" << a.value << " -> " << b.value
          << " per cycle)";
    }
  }
  if (collapse) {
    s.regime = Regime::kCollapse;
  } else if (rate < -2.0 * se && rate < -def.shakedown_rate) {
    // The permanent strain is still going back (dilation after the post-compaction): the run
    // has not reached a steady state; no regime is claimed.
    s.regime = Regime::kUndetermined;
    why << "the permanent strain decreases (" << rate << " +- " << se
        << " per cycle): no steady state within the run; run more cycles";
  } else if (!(rate > def.shakedown_rate) || !(rate > 2.0 * se)) {
    s.regime = Regime::kShakedown;
    why << "steady strain rate " << rate << " +- " << se << " per cycle is below "
        << def.shakedown_rate << " or not two standard errors above zero";
  } else {
    s.regime = Regime::kRatcheting;
    why << "constant strain rate " << rate << " +- " << se << " per cycle";
  }
  s.note = why.str();
  return s;
}

}  // namespace lab
