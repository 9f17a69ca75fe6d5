// Second-order polynomial y = a + b x + c x^2 (models::Quadratic) fitted to (x, y) pairs: the
// Poisson ratio zeta(dsigma) and the resilient modulus M_R(dsigma) of the paper, Sec. VII.B
// (paper: zeta = 0.336 - 0.208 dsigma + 3.061 dsigma^2, M_R = 335.7 - 316.8 dsigma +
// 229.1 dsigma^2, dsigma in units of P0, M_R in units of P0).
//
// Linear space (the default) is ordinary linear least squares, so the covariance equals
// s^2 (X'X)^-1 exactly (tests/calibration/polynomial_fit_test.cc). Log space fits
// ln y = ln(a + b x + c x^2) (y > 0 required). Parameter names {a, b, c}.
// Guard: fewer than 3 distinct x values cannot determine a quadratic (refused even with force);
// otherwise the CurveFitProblem condition-number guard applies.
#pragma once

#include <vector>

#include "calibration/curve_fit.h"
#include "calibration/residual_space.h"

namespace calib {

struct PolynomialFitOptions {
  ResidualSpace space = ResidualSpace::kLinear;
  CurveFitOptions fit;
};

CurveFitResult FitQuadratic(const std::vector<double>& x,
                            const std::vector<double>& y,
                            const PolynomialFitOptions& options);

}  // namespace calib
