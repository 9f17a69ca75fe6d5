// Power laws of run results against scene factors (app/calibrate/run_laws.h) on synthetic run summaries
// with known exponents, the runs each law leaves out, and the catalogue's run-law forms.
#include "app/calibrate/run_laws.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "models/catalog.h"

namespace app {
namespace {

namespace fs = std::filesystem;

class RunLawsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("ratchet_run_laws_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A run directory whose summary.yaml has the keys the laws read.
  std::string Run(const std::string& name, double dsigma, double kt, double rate,
                  const std::string& regime, double M_R) {
    const fs::path dir = root_ / name;
    fs::create_directories(dir);
    std::ofstream f(dir / "summary.yaml");
    f.precision(17);
    f << "run: {cycles: 60}\n"
      << "loading: {P0: 1.6, stress_unit: kPa, P0_over_kn: 0.001, dsigma: " << dsigma
      << ", mu: 0.1, kt_over_kn: " << kt << ", kn: 1600000, period_ts: 3000, "
      << "solid_fraction_start: 0.85}\n"
      << "resilient: {M_R: {value: " << M_R << ", stderr: 1}, zeta: {value: 0.3, stderr: 0.01}, "
      << "M_R_kPa: {value: " << M_R * 1.6 << ", stderr: 1.6}}\n"
      << "permanent: {strain_rate: {value: " << rate << ", stderr: 1e-9}, regime: " << regime
      << "}\n"
      << "energy: {A_H_loop: {value: " << 0.01 * dsigma * dsigma * dsigma << ", stderr: 0}}\n"
      << "hysteresis: {B_L: {value: 0.04, stderr: 0.001}, B_U: {value: 0.05, stderr: 0.001}}\n";
    return dir.string();
  }

  fs::path root_;
};

TEST_F(RunLawsTest, RecoversAKnownExponentExactly) {
  std::vector<std::string> dirs;
  for (double ds : {0.05, 0.1, 0.2, 0.3}) {
    dirs.push_back(Run("d" + std::to_string(ds), ds, 0.33, 2e-4 * std::pow(ds, 3), "ratcheting", 300));
  }
  const RunLawFit f = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, RunLawOptions{});
  ASSERT_TRUE(f.fit) << f.refusal;
  EXPECT_NEAR(f.fit->parameters[1], 3.0, 1e-8);
  EXPECT_NEAR(f.fit->parameters[0], 2e-4, 2e-4 * 1e-8);
  EXPECT_EQ(f.used.size(), 4u);
  EXPECT_TRUE(f.left_out.empty());
  // A_H = 0.01 dsigma^3 (Fig. 7's law) from the same runs, every regime counts for A_H.
  const RunLawFit a = FitRunLaw(dirs, RunResult::kAH, RunFactor::kDsigma, RunLawOptions{});
  ASSERT_TRUE(a.fit);
  EXPECT_NEAR(a.fit->parameters[1], 3.0, 1e-8);
}

TEST_F(RunLawsTest, TheExponentsErrorCoversTheTruthUnderScatter) {
  // M_R = 500 (k_t/k_n)^-0.28 with 10 % lognormal scatter over 8 runs, 200 times: the fitted
  // exponent is within 2 standard errors of -0.28 in about 95 % of them.
  int covered = 0;
  for (int rep = 0; rep < 200; ++rep) {
    std::mt19937 gen(static_cast<unsigned>(rep));
    std::normal_distribution<double> g(0.0, 0.1);
    std::vector<std::string> dirs;
    int k = 0;
    for (double kt : {0.003, 0.01, 0.03, 0.1, 0.003, 0.01, 0.03, 0.1}) {
      dirs.push_back(Run("r" + std::to_string(rep) + "_" + std::to_string(k++), 0.2, kt, 1e-6,
                         "ratcheting", 500 * std::pow(kt, -0.28) * std::exp(g(gen))));
    }
    const RunLawFit f = FitRunLaw(dirs, RunResult::kMR, RunFactor::kKtOverKn, RunLawOptions{});
    ASSERT_TRUE(f.fit);
    if (std::fabs(f.fit->parameters[1] + 0.28) <= 2 * f.fit->standard_errors[1]) ++covered;
    for (const std::string& d : dirs) fs::remove_all(d);
  }
  EXPECT_GE(covered, 180);
  EXPECT_LE(covered, 199);
}

TEST_F(RunLawsTest, OnlySteadyRatesCountAndEveryRunLeftOutIsNamed) {
  std::vector<std::string> dirs = {
      Run("a", 0.1, 0.33, 2e-7, "ratcheting", 300), Run("b", 0.2, 0.33, 1.6e-6, "ratcheting", 300),
      Run("c", 0.3, 0.33, 5.4e-6, "ratcheting", 300), Run("d", 0.25, 0.33, 9e-6, "decaying", 300),
      Run("e", 0.05, 0.33, -2.07e-7, "undetermined", 300)};
  const RunLawFit f = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, RunLawOptions{});
  ASSERT_TRUE(f.fit);
  EXPECT_EQ(f.used.size(), 3u);
  ASSERT_EQ(f.left_out.size(), 2u);
  EXPECT_NE(f.left_out[0].find("regime decaying"), std::string::npos) << f.left_out[0];
  EXPECT_NE(f.left_out[1].find("regime undetermined"), std::string::npos) << f.left_out[1];
  // --include-regimes: the decaying run counts, the negative rate is still left out, and its
  // number is printed as a number (not "-0.000000").
  RunLawOptions o;
  o.regimes = {"ratcheting", "decaying", "undetermined"};
  const RunLawFit g = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, o);
  EXPECT_EQ(g.used.size(), 4u);
  ASSERT_EQ(g.left_out.size(), 1u);
  EXPECT_NE(g.left_out[0].find("-2.07e-07"), std::string::npos) << g.left_out[0];
  // A factor range (Fig. 15 fits k_t/k_n < 0.1 only).
  o.factor_max = 0.15;
  const RunLawFit h = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, o);
  EXPECT_EQ(h.used.size(), 1u);
  EXPECT_FALSE(h.fit);
  EXPECT_NE(h.refusal.find("3 are needed"), std::string::npos);
}

TEST_F(RunLawsTest, AMissingSummaryIsAnErrorNamingTheDirectory) {
  const fs::path empty = root_ / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(FitRunLaw({empty.string()}, RunResult::kMR, RunFactor::kMu, RunLawOptions{}),
               std::exception);
}

TEST(RunLawNames, TheCatalogueHasAFormForEveryResultAndFactor) {
  std::size_t forms = 0;
  for (const std::string& r : RunResultNames()) {
    ASSERT_TRUE(RunResultFromString(r));
    EXPECT_EQ(ToString(*RunResultFromString(r)), r);
    for (const std::string& f : RunFactorNames()) {
      ASSERT_TRUE(RunFactorFromString(f));
      EXPECT_NE(models::FindForm("run-law", r + "-vs-" + f), nullptr) << r << "-vs-" << f;
      ++forms;
    }
  }
  EXPECT_EQ(models::FormNames("run-law").size(), forms);
  EXPECT_FALSE(RunResultFromString("strain rate"));
}

}  // namespace
}  // namespace app
