#include "calibration/predictor_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace calib {

bool Varies(const std::vector<double>& values) {
  if (values.empty()) return false;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double scale = std::max(std::abs(*lo), std::abs(*hi));
  return (*hi - *lo) > 1e-12 * scale;
}

double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  if (n != b.size() || n < 2 || !Varies(a) || !Varies(b)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

std::vector<std::string> CollinearityProblems(const std::vector<std::string>& names,
                                              const std::vector<std::vector<double>>& columns,
                                              double max_abs_correlation) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (!Varies(columns[i])) {
      out.push_back("predictor " + names[i] + " does not vary: its coefficient cannot be " +
                    "estimated from these data");
    }
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    for (std::size_t j = i + 1; j < columns.size(); ++j) {
      const double r = Correlation(columns[i], columns[j]);
      if (std::isfinite(r) && std::abs(r) > max_abs_correlation) {
        std::ostringstream os;
        os.precision(6);
        os << "collinear predictors: " << names[i] << " and " << names[j] << " have correlation "
           << r << " (|r| > " << max_abs_correlation << ")";
        out.push_back(os.str());
      }
    }
  }
  return out;
}

}  // namespace calib
