// Ordinary linear least squares, used for start values of models that are linear after a
// transformation (a power law in log space) and for the exact polynomial solution.
#pragma once

#include <vector>

namespace calib {

// Minimum-norm solution b of  min |X b - y|^2  with X = [1, columns...] (intercept first).
// Collinear or constant columns do not fail: the minimum-norm solution is returned (the caller's
// identifiability checks decide whether it may be used). Empty if the sizes do not match.
std::vector<double> LinearLeastSquaresWithIntercept(const std::vector<std::vector<double>>& columns,
                                                    const std::vector<double>& y);

}  // namespace calib
