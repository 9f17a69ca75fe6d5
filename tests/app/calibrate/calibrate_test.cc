// Tests of app/calibrate/ called as a library (not through the program): the job of
// `ratchet calibrate` on tables with known answers, the material-file entry of a fit, and the
// file:line a refusal names.
#include "app/calibrate/calibrate.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/calibrate/fitted.h"
#include "app/calibrate/polynomial.h"
#include "app/calibrate/resilient.h"
#include "app/formats/material_file.h"
#include "app/io/command_error.h"
#include "app/io/diagnostics.h"

namespace {

namespace fs = std::filesystem;

class CalibrateTest : public ::testing::Test {
 public:
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(P(name)) << text;
  }

 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ratchet_calibrate_lib_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// M_R = k (theta/pa)^n exactly (k-theta, normalised; theta = sigma_d + 3 sigma3), kPa.
constexpr double kK = 120e3, kN = 0.55, kPa = 101.325;

std::string KThetaTable() {
  std::ostringstream t;
  t.precision(17);
  t << "sigma3 [kPa],sigma_d [kPa],M_R [kPa]\n";
  for (double s3 : {20.7, 34.5, 68.9, 103.4, 137.9}) {
    for (double sd : {0.5 * s3, 1.0 * s3, 2.0 * s3}) {
      t << s3 << "," << sd << "," << kK * std::pow((sd + 3.0 * s3) / kPa, kN) << "\n";
    }
  }
  return t.str();
}

TEST_F(CalibrateTest, KThetaOnExactDataRecoversTheCoefficients) {
  Write("t.csv", KThetaTable());
  app::CalibrateOptions o;
  o.inputs = {P("t.csv")};
  o.model = "k-theta";
  o.out = P("m.yaml");
  o.quiet = true;
  app::Calibrate(o);
  const material::MaterialFile m = material::ReadMaterialFile(P("m.yaml"));
  ASSERT_EQ(m.models.size(), 1u);
  const material::ModelEntry& e = m.models[0];
  EXPECT_EQ(e.model(), models::Model::kKTheta);
  EXPECT_EQ(e.Info().form_name, "normalised");
  EXPECT_NEAR(e.Coefficient("k").value, kK, 1e-6 * kK);
  EXPECT_NEAR(e.Coefficient("n").value, kN, 1e-7);
  EXPECT_DOUBLE_EQ(e.Constant("eta"), kPa);
  EXPECT_EQ(*e.n_points, 15);
  ASSERT_TRUE(e.stress_range.sigma3.has_value());
  EXPECT_DOUBLE_EQ(e.stress_range.sigma3->min, 20.7);
  EXPECT_DOUBLE_EQ(e.stress_range.sigma3->max, 137.9);
  EXPECT_EQ(m.name, "t");  // the first input's stem
}

// The k-theta table in t.csv, and the options that fit it into m.yaml, quietly.
app::CalibrateOptions KThetaJob(const CalibrateTest& t) {
  t.Write("t.csv", KThetaTable());
  app::CalibrateOptions o;
  o.inputs = {t.P("t.csv")};
  o.out = t.P("m.yaml");
  o.quiet = true;
  o.model = "k-theta";
  return o;
}

TEST_F(CalibrateTest, ASecondModelIsAddedAndTheSameModelReplaced) {
  app::CalibrateOptions o = KThetaJob(*this);
  app::Calibrate(o);
  o.model = "uzan";
  app::Calibrate(o);
  o.model = "k-theta";
  app::Calibrate(o);
  const material::MaterialFile m = material::ReadMaterialFile(P("m.yaml"));
  ASSERT_EQ(m.models.size(), 2u);
  EXPECT_EQ(m.models[0].model(), models::Model::kKTheta);
  EXPECT_EQ(m.models[1].model(), models::Model::kUzan);
  // Uzan on k-theta data: the deviator exponent is 0.
  EXPECT_NEAR(m.models[1].Coefficient("m").value, 0.0, 1e-6);
  // Each model keeps the command that made it; the file's is the last fit's.
  ASSERT_TRUE(m.provenance.has_value());
  EXPECT_NE(m.provenance->command.find("--model k-theta"), std::string::npos)
      << m.provenance->command;
  ASSERT_TRUE(m.models[0].provenance.has_value());
  EXPECT_EQ(m.models[0].provenance->command, m.provenance->command);
  ASSERT_TRUE(m.models[1].provenance.has_value());
  EXPECT_NE(m.models[1].provenance->command.find("--model uzan"), std::string::npos)
      << m.models[1].provenance->command;
}

// A file of one model says its provenance once; a model added to a file written by another
// command (here a hand-written one standing for `ratchet lab`) leaves the older entry the
// file's old provenance, so that neither loses its origin.
TEST_F(CalibrateTest, AModelAddedToAnotherCommandsFileLeavesTheOlderEntryItsProvenance) {
  app::CalibrateOptions o = KThetaJob(*this);
  app::Calibrate(o);
  {
    const material::MaterialFile one = material::ReadMaterialFile(P("m.yaml"));
    ASSERT_TRUE(one.provenance.has_value());
    EXPECT_FALSE(one.models[0].provenance.has_value());
  }
  material::MaterialFile lab = material::ReadMaterialFile(P("m.yaml"));
  lab.provenance->command = "ratchet lab t.csv --out m.yaml";
  lab.provenance->created = "2026-12-01T00:00:00Z";
  material::WriteMaterialFile(P("m.yaml"), lab);
  o.model = "uzan";
  app::Calibrate(o);
  const material::MaterialFile m = material::ReadMaterialFile(P("m.yaml"));
  ASSERT_EQ(m.models.size(), 2u);
  ASSERT_TRUE(m.models[0].provenance.has_value());
  EXPECT_EQ(m.models[0].provenance->command, "ratchet lab t.csv --out m.yaml");
  EXPECT_EQ(m.models[0].provenance->created, "2026-12-01T00:00:00Z");
  ASSERT_TRUE(m.models[1].provenance.has_value());
  EXPECT_EQ(m.models[1].provenance->command, m.provenance->command);
  EXPECT_NE(m.provenance->command.find("--model uzan"), std::string::npos);
}

TEST_F(CalibrateTest, TheSameInputTwiceIsRefused) {
  Write("t.csv", KThetaTable());
  app::CalibrateOptions o;
  o.inputs = {P("t.csv"), (dir_ / "." / "t.csv").string()};
  o.model = "k-theta";
  o.out = P("m.yaml");
  try {
    app::Calibrate(o);
    FAIL() << "no refusal";
  } catch (const app::CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("is given twice"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(P("m.yaml")));
}

TEST_F(CalibrateTest, PolynomialOnAnExactParabola) {
  std::ostringstream t;
  t.precision(17);
  t << "dsigma,zeta\n";
  for (double x : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6})
    t << x << "," << 0.2 + 0.3 * x - 0.4 * x * x << "\n";
  Write("z.csv", t.str());
  app::CalibrateOptions o;
  o.inputs = {P("z.csv")};
  o.model = "poisson-poly";
  const app::Fitted f = app::FitPolynomial(o, false);
  ASSERT_TRUE(f.fit.accepted) << f.fit.refusal;
  EXPECT_NEAR(f.fit.parameters[0], 0.2, 1e-10);
  EXPECT_NEAR(f.fit.parameters[1], 0.3, 1e-10);
  EXPECT_NEAR(f.fit.parameters[2], -0.4, 1e-10);
  ASSERT_TRUE(f.range.dsigma.has_value());
  EXPECT_DOUBLE_EQ(f.range.dsigma->min, 0.1);
  EXPECT_DOUBLE_EQ(f.range.dsigma->max, 0.6);
  ASSERT_EQ(f.origins.size(), 6u);
  EXPECT_EQ(f.origins[0].line, 2);  // the CSV line of the first data row
  // The plot: the data and 51 points of the fitted parabola.
  ASSERT_EQ(f.plot.series.size(), 2u);
  EXPECT_EQ(f.plot.series[1].x.size(), 51u);
}

TEST_F(CalibrateTest, ResilientPlotsShowTheDataAndTheDiagonal) {
  Write("t.csv", KThetaTable());
  app::CalibrateOptions o;
  o.inputs = {P("t.csv")};
  o.model = "k-theta";
  const app::Fitted f = app::FitResilient(o, false);
  ASSERT_TRUE(f.fit.accepted) << f.fit.refusal;
  // 5 confining stresses: a data series and a model series each.
  EXPECT_EQ(f.plot.series.size(), 10u);
  ASSERT_EQ(f.predicted.series.size(), 2u);
  const rio::PlotSeries& diagonal = f.predicted.series[1];
  ASSERT_EQ(diagonal.x.size(), 2u);
  EXPECT_EQ(diagonal.x, diagonal.y);
  ASSERT_TRUE(f.arithmetic.has_value());
  EXPECT_NEAR(f.arithmetic->r2, 1.0, 1e-10);
}

TEST(MaterialEntry, HoldsAbsentCoefficientsAtZeroAndDropsAPartialCovariance) {
  app::Fitted f;
  f.form = &models::FormOf(models::Model::kStrainRate, models::Form::kCombined);
  f.fit.accepted = true;
  f.fit.parameter_names = {"C", "exp_dsigma"};
  f.fit.parameters = {2e-6, 3.0};
  f.fit.standard_errors = {1e-7, 0.1};
  f.fit.covariance_available = true;
  f.fit.covariance = {1e-14, 0.0, 0.0, 0.01};
  f.fit.num_residuals = 9;
  const material::ModelEntry e = app::MaterialEntry(f);
  ASSERT_EQ(e.coefficients.size(), 5u);  // every catalogue coefficient of the form
  EXPECT_EQ(e.Coefficient("C").value, 2e-6);
  EXPECT_EQ(e.Coefficient("exp_dsigma").value, 3.0);
  EXPECT_EQ(e.Coefficient("exp_mu").value, 0.0);
  EXPECT_TRUE(std::isnan(e.Coefficient("exp_mu").std_error));
  EXPECT_TRUE(e.covariance.empty());  // 2 x 2 for a 5-coefficient form
  EXPECT_FALSE(e.units.has_value());  // a dimensionless law
}

TEST(MaterialEntry, KeepsAFiniteCovarianceAndDropsANonFiniteOne) {
  app::Fitted f;
  f.form = &models::FormOf(models::Model::kKTheta, models::Form::kNormalised);
  f.fit.parameter_names = {"k", "n"};
  f.fit.parameters = {1e5, 0.5};
  f.fit.standard_errors = {10.0, 0.01};
  f.fit.covariance_available = true;
  f.fit.covariance = {100.0, 0.01, 0.01, 1e-4};
  EXPECT_EQ(app::MaterialEntry(f).covariance.size(), 2u);
  f.fit.covariance[3] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(app::MaterialEntry(f).covariance.empty());
  f.fit.parameters[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(app::MaterialEntry(f), app::CommandError);
}

TEST(WithOrigin, NamesTheFileAndLineOfTheRefusedPoint) {
  const std::vector<app::Origin> origins = {{"a.csv", 2}, {"a.csv", 3}, {"run/summary.yaml", 0}};
  EXPECT_EQ(app::WithOrigin("point 2: M_R <= 0", origins), "point 2: M_R <= 0 (a.csv:3)");
  EXPECT_EQ(app::WithOrigin("point 3: bad", origins), "point 3: bad (run/summary.yaml)");
  EXPECT_EQ(app::WithOrigin("point 9: bad", origins), "point 9: bad");
  EXPECT_EQ(app::WithOrigin("too few points", origins), "too few points");
}

// The provenance's command line repeats the fit: every option away from its default is in it,
// numbers exactly, and a word the shell would split or expand is quoted.
TEST(CalibrateCommandLine, NamesEveryOptionThatIsNotAtItsDefault) {
  app::CalibrateOptions a;
  a.inputs = {"runs/m0000", "my runs/m0001"};
  a.model = "run-law";
  a.out = "rate.yaml";
  EXPECT_EQ(app::CalibrateCommandLine(a),
            "ratchet calibrate runs/m0000 'my runs/m0001' --model run-law --out rate.yaml");
  a.space = "linear";
  a.units = "kPa";
  a.delimiter = ";";
  a.decimal = ",";
  a.loss = "huber";
  a.loss_scale = 0.1;
  a.name = "base's";
  a.include_regimes = {"decaying", "undetermined"};
  a.pool_trend = true;
  a.shakedown_rate = 0.0;
  a.result = "strain_rate";
  a.factor = "dsigma";
  a.factor_range = {0.05, 1.0 / 3.0};
  a.force = true;
  a.quiet = true;
  EXPECT_EQ(app::CalibrateCommandLine(a),
            "ratchet calibrate runs/m0000 'my runs/m0001' --model run-law --space linear "
            "--units kPa --delimiter ';' --decimal , --loss huber --loss-scale 0.1 "
            "--name 'base'\\''s' --include-regimes decaying,undetermined --pool-trend "
            "--shakedown-rate 0 --result strain_rate --factor dsigma "
            "--factor-range 0.05,0.3333333333333333 --force --out rate.yaml");
}

}  // namespace
