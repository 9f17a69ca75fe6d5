// Resilient-modulus fits on synthetic AASHTO T 307 base-course sequences generated from known
// coefficients: exact recovery without noise, recovery within two standard errors with noise,
// and the identifiability guard (single confining stress, too few points, collinear predictors).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibration/resilient_fit.h"
#include "models/resilient.h"

namespace calib {
namespace {

using ::testing::HasSubstr;

constexpr double kPa = models::kAtmosphericPressureKPa;  // [kPa]

// AASHTO T 307 base/subbase sequences 1-15: (sigma3, sigma_d) [kPa].
std::vector<std::pair<double, double>> T307() {
  return {{20.7, 20.7},  {20.7, 41.4},   {20.7, 62.1},   {34.5, 34.5},  {34.5, 68.9},
          {34.5, 103.4}, {68.9, 68.9},   {68.9, 137.9},  {68.9, 206.8}, {103.4, 68.9},
          {103.4, 103.4}, {103.4, 206.8}, {137.9, 103.4}, {137.9, 137.9}, {137.9, 275.8}};
}

std::vector<ResilientPoint> Synthetic(ResilientModel m,
                                      const std::vector<double>& k,
                                      double noise = 0.0,
                                      unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<ResilientPoint> pts;
  for (auto [s3, sd] : T307()) {
    ResilientPoint p = TriaxialPoint(s3, sd, 1.0);
    p.M_R = PredictResilientModulus(m, k, p, kPa) * std::exp(noise * n01(rng));
    pts.push_back(p);
  }
  return pts;
}

TEST(ResilientModel, StringsRoundTrip) {
  for (ResilientModel m : AllResilientModels()) {
    EXPECT_EQ(ResilientModelFromString(ToString(m)), m) << ToString(m);
  }
  EXPECT_EQ(ToString(ResilientModel::kNchrp128a), "nchrp-1-28a");
  EXPECT_EQ(ResilientModelFromString("MEPDG"), std::nullopt);
  EXPECT_EQ(ResilientParameterNames(ResilientModel::kMepdg),
            (std::vector<std::string>{"k1", "k2", "k3"}));
  EXPECT_EQ(NormalisingStressName(ResilientModel::kKTheta), "eta");
}

TEST(TriaxialPoint, ComputesBulkAndOctahedralStress) {
  const ResilientPoint p = TriaxialPoint(20.0, 60.0, 1e5);
  EXPECT_DOUBLE_EQ(p.theta, 120.0);
  EXPECT_DOUBLE_EQ(p.tau_oct, std::sqrt(2.0) / 3.0 * 60.0);
}

struct RecoveryCase {
  ResilientModel model;
  std::vector<double> k;
  ResidualSpace space;
};

class ResilientRecovery : public ::testing::TestWithParam<RecoveryCase> {};

TEST_P(ResilientRecovery, RecoversKnownCoefficientsExactlyWithoutNoise) {
  const RecoveryCase& c = GetParam();
  ResilientFitOptions options;
  options.space = c.space;
  const ResilientFitResult r = FitResilientModel(c.model, Synthetic(c.model, c.k), kPa, options);
  ASSERT_TRUE(r.fit.accepted) << r.fit.refusal;
  for (std::size_t i = 0; i < c.k.size(); ++i) {
    EXPECT_NEAR(r.fit.parameters[i], c.k[i], 1e-8 * std::max(1.0, std::abs(c.k[i])))
        << ToString(c.model) << " " << r.fit.parameter_names[i];
  }
  EXPECT_EQ(r.fit.num_residuals, 15);
  EXPECT_EQ(r.fit.residual_space, c.space);
  EXPECT_GT(r.fit.r2, 1.0 - 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Models,
    ResilientRecovery,
    ::testing::Values(
        RecoveryCase{ResilientModel::kKTheta, {2.0e4, 0.55}, ResidualSpace::kLog},
        RecoveryCase{ResilientModel::kKTheta, {2.0e4, 0.55}, ResidualSpace::kLinear},
        RecoveryCase{ResilientModel::kUzan, {3.0e4, 0.6, -0.1}, ResidualSpace::kLog},
        RecoveryCase{ResilientModel::kUzanEqual, {1.5e4, 0.3}, ResidualSpace::kLog},
        RecoveryCase{ResilientModel::kMepdg, {1.2, 0.6, -0.2}, ResidualSpace::kLog},
        RecoveryCase{ResilientModel::kMepdg, {1.2, 0.6, -0.2}, ResidualSpace::kLinear},
        RecoveryCase{ResilientModel::kWitczakUzan, {0.9, 0.5, 0.1}, ResidualSpace::kLog},
        RecoveryCase{ResilientModel::kNchrp128a, {1.1, 0.7, -0.3, -8.0, 1.4}, ResidualSpace::kLog}));

TEST(FitResilientModel, RecoversMepdgWithinTwoStandardErrorsWithNoise) {
  const std::vector<double> k = {1.2, 0.6, -0.2};
  // 2 % multiplicative (log-normal) scatter, typical of repeated T 307 sequences.
  const ResilientFitResult r =
      FitResilientModel(ResilientModel::kMepdg, Synthetic(ResilientModel::kMepdg, k, 0.02, 3), kPa, {});
  ASSERT_TRUE(r.fit.accepted) << r.fit.refusal;
  for (int i = 0; i < 3; ++i) {
    const double z = (r.fit.parameters[i] - k[i]) / r.fit.standard_errors[i];
    EXPECT_LE(std::abs(z), 2.0) << r.fit.parameter_names[i] << " = " << r.fit.parameters[i]
                                << " +- " << r.fit.standard_errors[i];
  }
  // s^2 estimates the log-space noise variance (0.02^2) within its sampling spread.
  EXPECT_NEAR(std::sqrt(r.fit.residual_variance), 0.02, 0.01);
  EXPECT_TRUE(r.fit.warnings.empty());
}

std::vector<ResilientPoint> SingleConfiningStress() {
  std::vector<ResilientPoint> pts;
  for (double sd : {34.5, 68.9, 103.4, 137.9, 206.8}) {
    ResilientPoint p = TriaxialPoint(34.5, sd, 1.0);
    p.M_R = PredictResilientModulus(ResilientModel::kMepdg, {1.2, 0.6, -0.2}, p, kPa);
    pts.push_back(p);
  }
  return pts;
}

TEST(FitResilientModel, RefusesMepdgAtASingleConfiningStress) {
  const ResilientFitResult r =
      FitResilientModel(ResilientModel::kMepdg, SingleConfiningStress(), kPa, {});
  EXPECT_FALSE(r.fit.accepted);
  EXPECT_THAT(r.fit.refusal, HasSubstr("single confining stress"));
  EXPECT_THAT(r.fit.refusal, HasSubstr("sigma3 = 34.5"));
  EXPECT_TRUE(std::isnan(r.fit.parameters[0]));  // no number without force
}

TEST(FitResilientModel, ForceReturnsTheFitWithTheReasonAsAWarning) {
  ResilientFitOptions options;
  options.fit.force = true;
  const ResilientFitResult r =
      FitResilientModel(ResilientModel::kMepdg, SingleConfiningStress(), kPa, options);
  EXPECT_TRUE(r.fit.accepted);
  EXPECT_TRUE(r.fit.refusal.empty());
  ASSERT_FALSE(r.fit.warnings.empty());
  EXPECT_THAT(r.fit.warnings[0], HasSubstr("forced: collinear predictors: a single confining"));
  EXPECT_TRUE(std::isfinite(r.fit.parameters[0]));
}

TEST(FitResilientModel, KThetaNeedsNoSecondConfiningStress) {
  std::vector<ResilientPoint> pts = SingleConfiningStress();
  const ResilientFitResult r = FitResilientModel(ResilientModel::kKTheta, pts, kPa, {});
  EXPECT_TRUE(r.fit.accepted) << r.fit.refusal;
}

TEST(FitResilientModel, RefusesTooFewPointsEvenWithForce) {
  std::vector<ResilientPoint> pts = Synthetic(ResilientModel::kMepdg, {1.2, 0.6, -0.2});
  pts.resize(3);
  ResilientFitOptions options;
  options.fit.force = true;
  const ResilientFitResult r = FitResilientModel(ResilientModel::kMepdg, pts, kPa, options);
  EXPECT_FALSE(r.fit.accepted);
  EXPECT_THAT(r.fit.refusal, HasSubstr("too few points: 3 observations for 3 free parameters"));
}

TEST(FitResilientModel, RefusesCorrelatedLogPredictors) {
  // sigma_d = 2 sigma3 everywhere: theta and tau_oct grow together (|r| > 0.985).
  std::vector<ResilientPoint> pts;
  for (double s3 : {20.7, 34.5, 68.9, 103.4, 137.9}) {
    ResilientPoint p = TriaxialPoint(s3, 2.0 * s3, 1.0);
    p.M_R = PredictResilientModulus(ResilientModel::kMepdg, {1.2, 0.6, -0.2}, p, kPa);
    pts.push_back(p);
  }
  const ResilientFitResult r = FitResilientModel(ResilientModel::kMepdg, pts, kPa, {});
  EXPECT_FALSE(r.fit.accepted);
  EXPECT_THAT(r.fit.refusal,
              HasSubstr("collinear predictors: ln(theta) and ln(tau_oct/pa + 1) have correlation"));
}

TEST(FitResilientModel, RefusesInvalidDataEvenWithForce) {
  std::vector<ResilientPoint> pts = Synthetic(ResilientModel::kKTheta, {2e4, 0.5});
  pts[4].M_R = -1.0;
  ResilientFitOptions options;
  options.fit.force = true;
  const ResilientFitResult r = FitResilientModel(ResilientModel::kKTheta, pts, kPa, options);
  EXPECT_FALSE(r.fit.accepted);
  EXPECT_THAT(r.fit.refusal, HasSubstr("point 5: M_R must be > 0, got -1"));
}

}  // namespace
}  // namespace calib
