// CurveFitProblem mechanics: option validation, fixed parameters, bounds, robust loss, the
// ill-conditioning guard and force, string round trips.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/curve_fit.h"

namespace calib {
namespace {

using ::testing::HasSubstr;

// y = a + b x.
struct Line {
  Line(double x, double y) : x_(x), y_(y) {}
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    r[0] = y_ - (p[0] + p[1] * x_);
    return true;
  }
  double x_, y_;
};

// y = (a + b) x: a and b are not separately identifiable.
struct SumSlope {
  SumSlope(double x, double y) : x_(x), y_(y) {}
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    r[0] = y_ - (p[0] + p[1]) * x_;
    return true;
  }
  double x_, y_;
};

template <typename F>
void AddPoints(CurveFitProblem* problem, const std::vector<double>& x, const std::vector<double>& y) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    problem->AddObservation(new ceres::AutoDiffCostFunction<F, 1, 2>(new F(x[i], y[i])), y[i]);
  }
}

const std::vector<double> kX = {0, 1, 2, 3, 4, 5};
const std::vector<double> kY = {1.1, 2.9, 5.2, 6.8, 9.1, 11.0};

TEST(CurveFitOptions, ValidationNamesTheFieldTheValueAndTheConstraint) {
  CurveFitOptions o;
  o.loss_scale = -1.0;
  std::string error;
  EXPECT_FALSE(o.IsValid(2, &error));
  EXPECT_EQ(error,
            "Invalid configuration. CurveFitOptions::loss_scale = -1. Violated constraint: "
            "loss_scale > 0");
  o = CurveFitOptions();
  o.fixed_parameters = {2};
  EXPECT_FALSE(o.IsValid(2, &error));
  EXPECT_THAT(error, HasSubstr("fixed_parameters[] = 2"));
}

TEST(CurveFitProblem, HoldsFixedParametersAndGivesThemZeroError) {
  CurveFitProblem p({"a", "b"}, {1.0, 0.0});
  AddPoints<Line>(&p, kX, kY);
  CurveFitOptions o;
  o.fixed_parameters = {0};
  const CurveFitResult r = p.Solve(o);
  ASSERT_TRUE(r.accepted) << r.refusal;
  EXPECT_EQ(r.Value("a"), 1.0);
  EXPECT_EQ(r.StandardError("a"), 0.0);
  EXPECT_GT(r.StandardError("b"), 0.0);
  EXPECT_EQ(r.num_free_parameters, 1);
  // Slope of the least-squares line through (x, y - 1) with zero intercept.
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < kX.size(); ++i) {
    sxy += kX[i] * (kY[i] - 1.0);
    sxx += kX[i] * kX[i];
  }
  EXPECT_NEAR(r.Value("b"), sxy / sxx, 1e-10);
}

TEST(CurveFitProblem, RespectsBoundsAndWarnsWhenOneIsActive) {
  CurveFitProblem p({"a", "b"}, {0.0, 1.0});
  AddPoints<Line>(&p, kX, kY);
  CurveFitOptions o;
  o.upper_bounds = {std::nullopt, 1.5};
  const CurveFitResult r = p.Solve(o);
  ASSERT_TRUE(r.accepted);
  EXPECT_NEAR(r.Value("b"), 1.5, 1e-12);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], HasSubstr("parameter b is at its upper bound 1.5"));
}

TEST(CurveFitProblem, RobustLossDownweightsAnOutlier) {
  std::vector<double> y = kY;
  y[5] = 40.0;  // one gross outlier, at the end where it has leverage
  CurveFitProblem p({"a", "b"}, {0.0, 1.0});
  AddPoints<Line>(&p, kX, y);
  const CurveFitResult plain = p.Solve({});
  CurveFitOptions o;
  o.loss = LossType::kCauchy;
  o.loss_scale = 0.5;
  const CurveFitResult robust = p.Solve(o);
  ASSERT_TRUE(plain.accepted && robust.accepted);
  EXPECT_GT(std::abs(plain.Value("b") - 2.0), 1.0);   // dragged by the outlier
  EXPECT_LT(std::abs(robust.Value("b") - 2.0), 0.1);  // close to the clean slope ~1.99
}

TEST(CurveFitProblem, RefusesAnUnidentifiableModelUnlessForced) {
  CurveFitProblem p({"a", "b"}, {0.5, 0.5});
  AddPoints<SumSlope>(&p, kX, kY);
  const CurveFitResult refused = p.Solve({});
  EXPECT_FALSE(refused.accepted);
  EXPECT_THAT(refused.refusal, HasSubstr("ill-conditioned Jacobian"));
  CurveFitOptions o;
  o.force = true;
  const CurveFitResult forced = p.Solve(o);
  EXPECT_TRUE(forced.accepted);
  ASSERT_FALSE(forced.warnings.empty());
  EXPECT_THAT(forced.warnings[0], HasSubstr("forced: ill-conditioned Jacobian"));
}

TEST(CurveFitProblem, RefusesAsManyPointsAsParameters) {
  CurveFitProblem p({"a", "b"}, {0.0, 1.0});
  AddPoints<Line>(&p, {0, 1}, {1, 3});
  CurveFitOptions o;
  o.force = true;  // cannot be forced: there is no residual variance to scale the covariance
  const CurveFitResult r = p.Solve(o);
  EXPECT_FALSE(r.accepted);
  EXPECT_THAT(r.refusal, HasSubstr("too few points: 2 observations for 2 free parameters"));
}

TEST(CurveFitStrings, RoundTrip) {
  for (LossType t : {LossType::kNone, LossType::kHuber, LossType::kCauchy}) {
    EXPECT_EQ(LossTypeFromString(ToString(t)), t);
  }
  for (ResidualSpace s : {ResidualSpace::kLog, ResidualSpace::kLinear}) {
    EXPECT_EQ(ResidualSpaceFromString(ToString(s)), s);
  }
  EXPECT_EQ(LossTypeFromString("l2"), std::nullopt);
  EXPECT_EQ(ResidualSpaceFromString("Log"), std::nullopt);
}

}  // namespace
}  // namespace calib
