// Collinearity checks on the predictors of a regression, before any fit is attempted
// (docs/design.md §5: a fit whose predictors are collinear is refused or flagged, never silently
// returned). A predictor that does not vary cannot have its coefficient estimated; two
// predictors with |Pearson correlation| close to 1 can only be estimated as a combination.
#pragma once

#include <string>
#include <vector>

namespace calib {

// True when the values are not all equal (relative spread above 1e-12).
bool Varies(const std::vector<double>& values);

// Pearson correlation of two equally long columns; NaN when either does not vary.
double Correlation(const std::vector<double>& a, const std::vector<double>& b);

// One message per problem: a predictor that does not vary, or a pair with
// |correlation| > max_abs_correlation ("collinear predictors: ln(theta) and ln(tau_oct/pa + 1)
// have correlation 0.9991 > 0.985"). Empty when the predictors are usable.
std::vector<std::string> CollinearityProblems(const std::vector<std::string>& names,
                                              const std::vector<std::vector<double>>& columns,
                                              double max_abs_correlation);

}  // namespace calib
