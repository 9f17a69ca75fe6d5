#include "calibration/linear_least_squares.h"

#include <Eigen/Dense>

namespace calib {

std::vector<double> LinearLeastSquaresWithIntercept(const std::vector<std::vector<double>>& columns,
                                                    const std::vector<double>& y) {
  const int n = static_cast<int>(y.size());
  const int k = static_cast<int>(columns.size());
  for (const auto& c : columns) {
    if (static_cast<int>(c.size()) != n) return {};
  }
  Eigen::MatrixXd x(n, k + 1);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = 1.0;
    for (int c = 0; c < k; ++c) x(i, c + 1) = columns[c][i];
    rhs(i) = y[i];
  }
  const Eigen::VectorXd b = x.completeOrthogonalDecomposition().solve(rhs);
  return std::vector<double>(b.data(), b.data() + b.size());
}

}  // namespace calib
