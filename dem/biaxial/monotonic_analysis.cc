#include "dem/biaxial/monotonic_analysis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace biaxial {

namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr double kFinalWindow = 0.2;     // the last fifth of the axial strain
constexpr double kPeakHalfWindow = 0.05;  // +- 5 % of the stage's axial strain about the peak
constexpr double kInitialFraction = 0.2;  // initial modulus: up to 20 % of the largest q - q0
constexpr double kSteadyRelative = 0.02;  // a change below 2 % of the mean is no change
constexpr double kSmoothHalfWidth = 0.025;  // running mean over +- 2.5 % of the axial strain
constexpr int kBlocks = 5;                 // the final window's trend from 5 block means

std::string Num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

// psi from the points [first, last] (indices), by the slope of eps_v against gamma; the reason
// is set when it cannot be measured.
Estimate DilatancyAngle(const std::vector<MonotonicPoint>& pts, std::size_t first,
                        std::size_t last, std::string* reason) {
  std::vector<double> gamma, eps_v;
  for (std::size_t k = first; k <= last && k < pts.size(); ++k) {
    gamma.push_back(2.0 * pts[k].eps_a - pts[k].eps_v);  // eps_a - eps_l
    eps_v.push_back(pts[k].eps_v);
  }
  const Estimate slope = LinearSlope(gamma, eps_v);
  Estimate psi;
  if (!std::isfinite(slope.value)) {
    *reason = "fewer than 3 samples (or no shear strain) in the window: raise samples";
    return psi;
  }
  const double s = -slope.value;
  if (std::fabs(s) >= 1.0) {
    *reason = "-d eps_v / d gamma = " + Num(s) + " is outside (-1, 1): no dilatancy angle";
    return psi;
  }
  psi.value = std::asin(s) * kDeg;
  psi.stderr_ = slope.stderr_ / std::sqrt(1.0 - s * s) * kDeg;
  return psi;
}

}  // namespace

double InertialNumber(double strain_rate_per_ts, double p_over_kn) {
  return 2.0 * strain_rate_per_ts / std::sqrt(M_PI * p_over_kn);
}

std::vector<MonotonicPoint> LastMonotonicStage(const std::vector<MonotonicPoint>& all) {
  std::vector<MonotonicPoint> out;
  if (all.empty()) return out;
  const int last = all.back().stage;
  for (const MonotonicPoint& p : all) {
    if (p.stage == last) out.push_back(p);
  }
  return out;
}

MonotonicResult AnalyseMonotonic(const std::vector<MonotonicPoint>& pts) {
  MonotonicResult r;
  r.points = static_cast<int>(pts.size());
  const std::string none = "fewer than 3 samples in the stage";
  if (pts.size() < 3) {
    r.peak_reason = r.residual_reason = r.E50_reason = r.initial_modulus_reason =
        r.dilatancy_peak_reason = r.dilatancy_residual_reason = none;
    return r;
  }
  r.stage = pts.front().stage;
  r.axial_strain = pts.back().eps_a;
  r.inertial_number_max = 0;
  r.sigma1_error_max = 0;
  for (const MonotonicPoint& p : pts) {
    r.inertial_number_max = std::max(r.inertial_number_max, p.inertial_number);
    r.sigma1_error_max = std::max(r.sigma1_error_max, std::fabs(p.sigma1 - 1.0));
  }

  // The final window and whether phi still changes across it: the least-squares slope of the
  // means of kBlocks consecutive blocks of its samples, so that its error reflects fluctuations
  // that last many samples (a small sample's rearrangements), not only sample-to-sample noise.
  r.final_window_from = (1.0 - kFinalWindow) * r.axial_strain;
  std::size_t window_first = pts.size() - 1;
  while (window_first > 0 && pts[window_first - 1].eps_a >= r.final_window_from) --window_first;
  const std::size_t in_window = pts.size() - window_first;
  std::vector<double> we, wphi;  // block means
  if (in_window >= 3 * static_cast<std::size_t>(kBlocks)) {
    for (int b = 0; b < kBlocks; ++b) {
      const std::size_t from = window_first + in_window * static_cast<std::size_t>(b) / kBlocks;
      const std::size_t to = window_first + in_window * static_cast<std::size_t>(b + 1) / kBlocks;
      double e = 0, f = 0;
      for (std::size_t k = from; k < to; ++k) {
        e += pts[k].eps_a;
        f += pts[k].friction_angle;
      }
      we.push_back(e / static_cast<double>(to - from));
      wphi.push_back(f / static_cast<double>(to - from));
    }
  }
  const Estimate slope = LinearSlope(we, wphi);
  const Estimate mean = MeanWithError(wphi);
  const double width = pts.back().eps_a - pts[window_first].eps_a;
  r.final_window_change = {slope.value * width, slope.stderr_ * width};
  const double change = r.final_window_change.value;
  r.final_window_steady =
      std::isfinite(change) &&
      std::fabs(change) <= std::max(2.0 * r.final_window_change.stderr_,
                                    kSteadyRelative * std::fabs(mean.value));
  const std::string window_text = "over the last fifth of the axial strain (eps_a " +
                                  Num(pts[window_first].eps_a) + " to " +
                                  Num(pts.back().eps_a) + ")";
  if (!std::isfinite(change)) {
    r.residual_reason = "fewer than " + std::to_string(3 * kBlocks) + " samples " + window_text +
                        ": raise samples";
  } else if (!r.final_window_steady) {
    r.residual_reason = "phi still " + std::string(change > 0 ? "rises" : "falls") + " by " +
                        Num(change) + " deg " + window_text +
                        ": no residual state reached; raise axial_strain";
  } else {
    r.friction_angle_residual = mean;
  }

  // The peak: the largest phi of the running mean over +- kSmoothHalfWidth of the axial strain
  // (a laboratory curve is smooth; a few hundred grains fluctuate), unless it lies in a final
  // window that still rises.
  const double half_width = kSmoothHalfWidth * r.axial_strain;
  std::vector<double> phi_smooth(pts.size()), q_smooth(pts.size());
  {
    std::size_t lo = 0, hi = 0;
    double sum_phi = 0, sum_q = 0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      while (hi < pts.size() && pts[hi].eps_a <= pts[k].eps_a + half_width) {
        sum_phi += pts[hi].friction_angle;
        sum_q += pts[hi].q;
        ++hi;
      }
      while (pts[lo].eps_a < pts[k].eps_a - half_width) {
        sum_phi -= pts[lo].friction_angle;
        sum_q -= pts[lo].q;
        ++lo;
      }
      phi_smooth[k] = sum_phi / static_cast<double>(hi - lo);
      q_smooth[k] = sum_q / static_cast<double>(hi - lo);
    }
  }
  std::size_t kp = 0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    if (phi_smooth[k] > phi_smooth[kp]) kp = k;
  }
  const bool still_rising = std::isfinite(change) && change > 0 && !r.final_window_steady;
  if (kp >= window_first && (still_rising || !std::isfinite(change))) {
    r.peak_reason = "no peak: phi is largest at eps_a = " + Num(pts[kp].eps_a) +
                    (still_rising ? ", in the last fifth of the axial strain, where it still rises by " +
                                        Num(change) + " deg"
                                  : ", in the last fifth of the axial strain") +
                    "; raise axial_strain";
  } else {
    r.friction_angle_peak = phi_smooth[kp];
    r.axial_strain_at_peak = pts[kp].eps_a;
    r.q_peak = q_smooth[kp];
  }

  // E50: the secant to half the peak deviator increment.
  const double q0 = pts.front().q;
  if (!std::isfinite(r.friction_angle_peak)) {
    r.E50_reason = "no peak (friction_angle_peak)";
  } else if (!(r.q_peak - q0 > 0)) {
    r.E50_reason = "the deviator did not rise above its value at the stage start";
  } else {
    const double half = 0.5 * (r.q_peak - q0);
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const double a = pts[k - 1].q - q0, b = pts[k].q - q0;
      if (b < half) continue;
      const double f = b > a ? (half - a) / (b - a) : 1.0;
      const double eps50 = pts[k - 1].eps_a + f * (pts[k].eps_a - pts[k - 1].eps_a);
      if (eps50 > 0) r.E50 = half / eps50;
      break;
    }
    if (!std::isfinite(r.E50)) r.E50_reason = "q - q0 reached half its peak at eps_a = 0";
  }

  // The initial tangent modulus.
  double dq_max = 0;
  for (const MonotonicPoint& p : pts) dq_max = std::max(dq_max, p.q - q0);
  std::vector<double> ie, iq;
  for (const MonotonicPoint& p : pts) {
    ie.push_back(p.eps_a);
    iq.push_back(p.q);
    if (p.q - q0 >= kInitialFraction * dq_max) break;
  }
  if (!(dq_max > 0)) {
    r.initial_modulus_reason = "the deviator did not rise above its value at the stage start";
  } else {
    r.initial_modulus = LinearSlope(ie, iq);
    if (!std::isfinite(r.initial_modulus.value)) {
      r.initial_modulus_reason = "fewer than 3 samples before q - q0 reaches 20 % of its "
                                 "largest value: raise samples";
    }
  }

  // Dilatancy about the peak and over the final window.
  if (!std::isfinite(r.friction_angle_peak)) {
    r.dilatancy_peak_reason = "no peak (friction_angle_peak)";
  } else {
    const double w = kPeakHalfWindow * r.axial_strain;
    std::size_t first = kp, last = kp;
    while (first > 0 && pts[first - 1].eps_a >= r.axial_strain_at_peak - w) --first;
    while (last + 1 < pts.size() && pts[last + 1].eps_a <= r.axial_strain_at_peak + w) ++last;
    r.dilatancy_angle_peak = DilatancyAngle(pts, first, last, &r.dilatancy_peak_reason);
  }
  r.dilatancy_angle_residual =
      DilatancyAngle(pts, window_first, pts.size() - 1, &r.dilatancy_residual_reason);
  return r;
}

}  // namespace biaxial
