// Power laws of run results against scene factors (app/calibrate/run_laws.h) on synthetic run summaries
// with known exponents, the runs each law leaves out, and the catalogue's run-law forms.
#include "app/calibrate/run_laws.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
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
  // `alpha`: the decay exponent and its error, written when given.
  std::string Run(const std::string& name, double dsigma, double kt, double rate,
                  const std::string& regime, double M_R,
                  std::optional<std::pair<double, double>> alpha = std::nullopt) {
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
      << "permanent: {strain_rate: {value: " << rate << ", stderr: 1e-9}, regime: " << regime;
    if (alpha) {
      f << ", decay_exponent: {value: " << alpha->first << ", stderr: " << alpha->second << "}";
    }
    f << "}\n"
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

// The group trend test (RunLawOptions::pool_trend): undetermined runs whose own trend is not
// resolved count when the group is steady, and only those.
TEST_F(RunLawsTest, UnresolvedTrendsCountWhenTheGroupIsSteady) {
  const std::pair<double, double> flat{0.05, 0.2}, falling{1.5, 0.3};
  const std::vector<std::string> dirs = {
      Run("a", 0.1, 0.33, 2e-7, "undetermined", 300, flat),
      Run("b", 0.15, 0.33, 6.75e-7, "undetermined", 300, std::pair{-0.05, 0.2}),
      Run("c", 0.2, 0.33, 1.6e-6, "undetermined", 300, flat),
      Run("d", 0.3, 0.33, 5.4e-6, "ratcheting", 300, std::pair{0.0, 0.08}),
      Run("e", 0.25, 0.33, 9e-6, "decaying", 300, falling),          // not a candidate
      Run("f", 0.12, 0.33, 3e-7, "undetermined", -5, flat),          // no elastic response
      Run("g", 0.12, 0.33, 1e-9, "undetermined", 300, flat)};        // rate not 2 s above 0
  RunLawOptions o;
  const RunLawFit alone = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, o);
  EXPECT_EQ(alone.used.size(), 1u);
  EXPECT_FALSE(alone.pooled);
  o.pool_trend = true;
  const RunLawFit group = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, o);
  ASSERT_TRUE(group.pooled);
  // a, b, c and the ratcheting d: 0.05, -0.05, 0.05 +- 0.2 and 0 +- 0.08 -> 0.0069 +- 0.0696.
  EXPECT_EQ(group.pooled->runs, 4);
  EXPECT_TRUE(group.pooled->steady);
  ASSERT_EQ(group.used.size(), 4u);
  EXPECT_EQ(std::count_if(group.used.begin(), group.used.end(),
                          [](const RunLawPoint& p) {
                            return p.regime == "undetermined, steady as a group";
                          }),
            3);
  ASSERT_TRUE(group.fit);
  EXPECT_NEAR(group.fit->parameters[1], 3.0, 1e-6);  // rate = 2e-4 dsigma^3 exactly
  ASSERT_EQ(group.left_out.size(), 3u);
  for (const std::string& w : group.left_out) {
    EXPECT_NE(w.find("cannot join the group test"), std::string::npos) << w;
  }
  // A group that still falls: the candidates are left out, saying why.
  const std::vector<std::string> still = {
      Run("h", 0.1, 0.33, 2e-7, "undetermined", 300, std::pair{0.6, 0.2}),
      Run("i", 0.2, 0.33, 1.6e-6, "undetermined", 300, std::pair{0.5, 0.2}),
      Run("j", 0.3, 0.33, 5.4e-6, "undetermined", 300, std::pair{0.55, 0.2})};
  const RunLawFit no = FitRunLaw(still, RunResult::kStrainRate, RunFactor::kDsigma, o);
  ASSERT_TRUE(no.pooled);
  EXPECT_FALSE(no.pooled->steady);
  EXPECT_TRUE(no.used.empty());
  ASSERT_EQ(no.left_out.size(), 3u);
  EXPECT_NE(no.left_out[0].find("group test does not show a steady rate"), std::string::npos)
      << no.left_out[0];
  // One candidate alone: no group test is made, and the reason says so (not a line of nan).
  const RunLawFit one = FitRunLaw({Run("k", 0.1, 0.33, 2e-7, "undetermined", 300, flat)},
                                  RunResult::kStrainRate, RunFactor::kDsigma, o);
  ASSERT_TRUE(one.pooled);
  EXPECT_FALSE(one.pooled->steady);
  ASSERT_EQ(one.left_out.size(), 1u);
  EXPECT_NE(one.left_out[0].find("group trend test not made: 1 run"), std::string::npos)
      << one.left_out[0];
  EXPECT_EQ(one.left_out[0].find("nan"), std::string::npos) << one.left_out[0];
}

// RunLawOptions::shakedown_rate: each run's regime re-derived from its summary by the lab's own
// regime tests under another threshold. The summaries below were classified at the default
// 2.25e-8 (Werkmeister's bound); the paper's shakedown is a rate not above zero.
TEST_F(RunLawsTest, TheRegimeIsReDerivedUnderTheLawsShakedownThreshold) {
  const std::pair<double, double> flat{0.0, 0.05};
  // rate = 1e-8 (dsigma / 0.05)^3 exactly; stderr 1e-9 in every run.
  const std::vector<std::string> dirs = {
      Run("a", 0.05, 0.33, 1e-8, "shakedown", 300, flat),   // 10 s.e. above 0, below 2.25e-8
      Run("b", 0.1, 0.33, 8e-8, "ratcheting", 300, flat),
      Run("c", 0.2, 0.33, 6.4e-7, "ratcheting", 300, flat),
      Run("d", 0.3, 0.33, 2.16e-6, "ratcheting", 300, flat),
      Run("e", 0.07, 0.33, 1.5e-9, "shakedown", 300, flat),  // not 2 s.e. above 0: shakedown
      Run("f", 0.08, 0.33, 2e-8, "shakedown", 300, std::pair{1.0, 0.1})};  // still falling
  RunLawOptions o;
  const RunLawFit as_run = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, o);
  EXPECT_EQ(as_run.used.size(), 3u);
  EXPECT_TRUE(as_run.reclassified.empty());
  o.shakedown_rate = 0.0;
  const RunLawFit paper = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, o);
  ASSERT_EQ(paper.used.size(), 4u);
  ASSERT_TRUE(paper.fit);
  EXPECT_NEAR(paper.fit->parameters[1], 3.0, 1e-8);
  ASSERT_EQ(paper.reclassified.size(), 2u);  // a -> ratcheting, f -> decaying; e unchanged
  EXPECT_NE(paper.reclassified[0].find("regime ratcheting with shakedown_rate 0 (summary.yaml: "
                                       "shakedown)"),
            std::string::npos)
      << paper.reclassified[0];
  EXPECT_NE(paper.reclassified[1].find("regime decaying"), std::string::npos)
      << paper.reclassified[1];
  ASSERT_EQ(paper.left_out.size(), 2u);
  EXPECT_NE(paper.left_out[0].find("regime shakedown"), std::string::npos) << paper.left_out[0];
  EXPECT_NE(paper.left_out[1].find("regime decaying"), std::string::npos) << paper.left_out[1];
  // A higher threshold turns a ratcheting run below it into shakedown.
  o.shakedown_rate = 1e-7;
  const RunLawFit high = FitRunLaw(dirs, RunResult::kStrainRate, RunFactor::kDsigma, o);
  EXPECT_EQ(high.used.size(), 2u);
  EXPECT_FALSE(high.fit);
  // Results other than the strain rate do not look at regimes.
  const RunLawFit mr = FitRunLaw(dirs, RunResult::kMR, RunFactor::kDsigma, o);
  EXPECT_EQ(mr.used.size(), 6u);
  EXPECT_TRUE(mr.reclassified.empty());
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
      EXPECT_NE(models::FindForm(models::Model::kRunLaw, r + "-vs-" + f), nullptr)
          << r << "-vs-" << f;
      ++forms;
    }
  }
  EXPECT_EQ(models::FormNames(models::Model::kRunLaw).size(), forms);
  EXPECT_FALSE(RunResultFromString("strain rate"));
}

// On a plot (gnuplot's enhanced text) "_x" is a subscript: no label may subscript a whole word,
// as strain_rate or P0_over_kn did before they had labels of their own.
TEST(RunLawNames, EveryResultAndFactorHasAPlotLabelWithoutSubscriptedWords) {
  std::vector<std::string> names = RunResultNames();
  names.insert(names.end(), RunFactorNames().begin(), RunFactorNames().end());
  for (const std::string& n : names) {
    const auto [word, axis] = RunNamePlotLabel(n);
    for (const std::string& label : {word, axis}) {
      ASSERT_FALSE(label.empty()) << n;
      for (std::size_t k = 0; k + 2 < label.size(); ++k) {
        EXPECT_FALSE(label[k] == '_' && std::isalpha(static_cast<unsigned char>(label[k + 1])) &&
                     std::isalpha(static_cast<unsigned char>(label[k + 2])))
            << n << " -> " << label;
      }
    }
  }
  EXPECT_EQ(RunNamePlotLabel("strain_rate").second, "strain rate [1/cycle]");
  EXPECT_EQ(RunNamePlotLabel("not_a_name").first, "not_a_name");
}

}  // namespace
}  // namespace app
