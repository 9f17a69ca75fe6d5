// Quadratic fits (paper Sec. VII.B): exact recovery, the linear-model covariance identity
// C = s^2 (X'X)^-1, and the too-few-distinct-x refusal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "calibration/polynomial_fit.h"

namespace calib {
namespace {

using ::testing::HasSubstr;

const std::vector<double> kDsigma = {0.04, 0.06, 0.08, 0.10, 0.14, 0.18, 0.22, 0.26, 0.30, 0.35};

TEST(FitQuadratic, RecoversThePaperPoissonPolynomialExactly) {
  // zeta = 0.336 - 0.208 dsigma + 3.061 dsigma^2 (paper Sec. VII.B).
  std::vector<double> zeta;
  for (double x : kDsigma) zeta.push_back(0.336 - 0.208 * x + 3.061 * x * x);
  for (ResidualSpace space : {ResidualSpace::kLinear, ResidualSpace::kLog}) {
    PolynomialFitOptions options;
    options.space = space;
    const CurveFitResult r = FitQuadratic(kDsigma, zeta, options);
    ASSERT_TRUE(r.accepted) << r.refusal;
    EXPECT_NEAR(r.Value("a"), 0.336, 1e-8 * 0.336);
    EXPECT_NEAR(r.Value("b"), -0.208, 1e-8 * 0.208);
    EXPECT_NEAR(r.Value("c"), 3.061, 1e-8 * 3.061);
    EXPECT_EQ(r.residual_space, space);
  }
}

TEST(FitQuadratic, CovarianceEqualsResidualVarianceTimesInverseNormalMatrix) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<double> mr;  // M_R = 335.7 - 316.8 dsigma + 229.1 dsigma^2 (units of P0) + noise
  for (double x : kDsigma) mr.push_back(335.7 - 316.8 * x + 229.1 * x * x + noise(rng));
  const CurveFitResult r = FitQuadratic(kDsigma, mr, {});
  ASSERT_TRUE(r.accepted) << r.refusal;

  const int n = static_cast<int>(kDsigma.size());
  Eigen::MatrixXd x(n, 3);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = 1.0;
    x(i, 1) = kDsigma[i];
    x(i, 2) = kDsigma[i] * kDsigma[i];
    y(i) = mr[i];
  }
  const Eigen::MatrixXd xtx_inv = (x.transpose() * x).inverse();
  const Eigen::VectorXd beta = xtx_inv * x.transpose() * y;
  const double s2 = (y - x * beta).squaredNorm() / (n - 3);
  EXPECT_NEAR(r.residual_variance / s2, 1.0, 1e-9);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.parameters[i], beta(i), 1e-9 * std::abs(beta(i)));
    for (int j = 0; j < 3; ++j) {
      const double expected = s2 * xtx_inv(i, j);
      EXPECT_NEAR(r.covariance[i * 3 + j], expected, 1e-7 * std::abs(expected)) << i << "," << j;
    }
    EXPECT_NEAR(r.standard_errors[i], std::sqrt(s2 * xtx_inv(i, i)),
                1e-7 * std::sqrt(s2 * xtx_inv(i, i)));
  }
}

TEST(FitQuadratic, RefusesFewerThanThreeDistinctX) {
  const CurveFitResult r = FitQuadratic({0.1, 0.1, 0.2, 0.2}, {1.0, 1.1, 2.0, 2.1}, {});
  EXPECT_FALSE(r.accepted);
  EXPECT_THAT(r.refusal, HasSubstr("too few distinct x values: 2"));
}

}  // namespace
}  // namespace calib
