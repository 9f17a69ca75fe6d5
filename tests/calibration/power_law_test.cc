// Strain-rate power laws (paper Eqs. 21-23 and the combined Eq. 27) with free exponents.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibration/power_law.h"
#include "models/permanent.h"

namespace calib {
namespace {

using ::testing::HasSubstr;

// Eq. 27 with the paper's exponents: rate = C (P0/kn) dsigma^3 mu^-2 (kt/kn)^-0.3.
double Eq27(double c, double p0, double ds, double mu, double kt) {
  return c * p0 * std::pow(ds, 3.0) * std::pow(mu, -2.0) * std::pow(kt, -0.3);
}

std::vector<StrainRatePoint> Grid(double noise, unsigned seed, bool vary_mu = true) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<StrainRatePoint> pts;
  for (double p0 : {1e-4, 1e-3, 1e-2}) {
    for (double ds : {0.1, 0.2, 0.3}) {
      for (double mu : {0.1, 0.2, 0.4}) {
        for (double kt : {0.01, 0.1, 0.5}) {
          const double m = vary_mu ? mu : 0.1;
          pts.push_back({p0, ds, m, kt, Eq27(0.05, p0, ds, m, kt) * std::exp(noise * n01(rng))});
        }
      }
    }
  }
  return pts;
}

TEST(PowerLaw, AgreesWithTheModelsStrainRateLaws) {
  const double p[5] = {0.05, 1.1, 2.9, -1.8, -0.35};
  const double x[4] = {2e-3, 0.2, 0.15, 0.3};
  EXPECT_DOUBLE_EQ(PowerLaw(p, x, 4), models::StrainRateCombined(p, x[0], x[1], x[2], x[3]));
  EXPECT_DOUBLE_EQ(PowerLaw(p, x + 1, 1), models::StrainRatePower(p, x[1]));
}

TEST(FitStrainRateLaw, RecoversEq27ExponentsExactlyWithoutNoise) {
  const CurveFitResult r = FitStrainRateLaw(Grid(0.0, 1), {});
  ASSERT_TRUE(r.accepted) << r.refusal;
  EXPECT_NEAR(r.Value("C"), 0.05, 1e-8 * 0.05);
  EXPECT_NEAR(r.Value("exp_p0"), 1.0, 1e-8);
  EXPECT_NEAR(r.Value("exp_dsigma"), 3.0, 1e-8);
  EXPECT_NEAR(r.Value("exp_mu"), -2.0, 1e-8);
  EXPECT_NEAR(r.Value("exp_kt"), -0.3, 1e-8);
  EXPECT_EQ(r.residual_space, ResidualSpace::kLog);
  EXPECT_EQ(r.num_residuals, 81);
}

TEST(FitStrainRateLaw, RecoversExponentsWithinTwoStandardErrorsWithNoise) {
  const CurveFitResult r = FitStrainRateLaw(Grid(0.1, 5), {});
  ASSERT_TRUE(r.accepted) << r.refusal;
  const std::vector<double> truth = {0.05, 1.0, 3.0, -2.0, -0.3};
  for (int i = 0; i < 5; ++i) {
    EXPECT_LE(std::abs(r.parameters[i] - truth[i]), 2.0 * r.standard_errors[i])
        << r.parameter_names[i] << " = " << r.parameters[i] << " +- " << r.standard_errors[i];
  }
}

TEST(FitStrainRateLaw, LeavesOutAConstantPredictorAndSaysSo) {
  const CurveFitResult r = FitStrainRateLaw(Grid(0.0, 1, /*vary_mu=*/false), {});
  ASSERT_TRUE(r.accepted) << r.refusal;
  EXPECT_EQ(r.parameter_names,
            (std::vector<std::string>{"C", "exp_p0", "exp_dsigma", "exp_kt"}));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], HasSubstr("mu = 0.1 in every run"));
  EXPECT_NEAR(r.Value("C"), 0.05 * std::pow(0.1, -2.0), 1e-8 * 5.0);  // mu^-2 absorbed
}

TEST(FitPowerLaw, FitsASinglePredictorLaw) {
  // d gamma / dN ~ dsigma^3 (Fig. 9b).
  PowerLawPredictor ds{"dsigma", {0.1, 0.15, 0.2, 0.25, 0.3}, ""};
  std::vector<double> y;
  for (double x : ds.values) y.push_back(2e-3 * std::pow(x, 3.0));
  const CurveFitResult r = FitPowerLaw({ds}, y, {});
  ASSERT_TRUE(r.accepted) << r.refusal;
  EXPECT_NEAR(r.Value("exp_dsigma"), 3.0, 1e-9);
}

TEST(FitPowerLaw, RefusesANonPositiveRate) {
  PowerLawPredictor ds{"dsigma", {0.1, 0.15, 0.2, 0.25}, ""};
  const CurveFitResult r = FitPowerLaw({ds}, {1e-6, 0.0, 2e-6, 3e-6}, {});
  EXPECT_FALSE(r.accepted);
  EXPECT_THAT(r.refusal, HasSubstr("point 2: the response must be > 0, got 0"));
}

}  // namespace
}  // namespace calib
