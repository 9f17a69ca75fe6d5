// Command-level tests of `ratchet fit` and `ratchet calibrate`: the built binary is run on files
// written into a temporary directory; exit status, outputs and diagnostics are checked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "app/io/plot.h"
#include "app/formats/material_file.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

struct Outcome {
  int status = -1;
  std::string output;  // stdout and stderr
};

Outcome Ratchet(const std::string& args) {
  const std::string cmd = std::string(RATCHET_BINARY_DIR) + "/ratchet " + args + " 2>&1";
  Outcome o;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) o.output.append(buf.data(), n);
  const int rc = pclose(p);
  o.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return o;
}

void Write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised names contain '/'
    dir_ = fs::temp_directory_path() / ("ratchet_calib_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// A fit whose covariance Ceres cannot compute (every point at one stress state: k-theta's two
// parameters are not separable) is reported by the program, as a warning of the forced fit;
// Ceres' own glog line about it ("Covariance matrix is near rank deficient", after "Logging
// before InitGoogleLogging") does not reach the user's terminal.
TEST_F(CommandTest, ACovarianceCeresCannotComputeIsOurWarningNotCeresLogLine) {
  Write(dir_ / "same.csv",
        "sigma3 [kPa],sigma_d [kPa],M_R [kPa]\n20,40,100\n20,40,110\n20,40,120\n20,40,125\n");
  const Outcome o = Ratchet("calibrate " + (dir_ / "same.csv").string() +
                            " --model k-theta --force --out " + (dir_ / "m.yaml").string());
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("warning: covariance unavailable: the Jacobian is rank deficient"));
  EXPECT_THAT(o.output, Not(HasSubstr("Covariance matrix is near rank deficient")));
  EXPECT_THAT(o.output, Not(HasSubstr("InitGoogleLogging")));
}

// Loops from Eqs. 18-19 (Fig. 8 constants), as in hysteresis_fit_test.cc; stresses times `scale`.
constexpr double kDsigma = 0.14, kBL = 0.04543, kBU = 0.05554, kMR = 300.0;

std::string LoopRows(int cycles, int n, double scale, bool run_columns) {
  std::ostringstream out;
  out.precision(17);
  out << (run_columns ? "t,stage,cycle,sigma1,sigma2,eps1,eps2,gamma,sliding_fraction\n"
                      : "t,sigma1,sigma2,eps1,eps2\n");
  const double h = 0.5 * kDsigma, gamma_r = kDsigma / kMR, gamma0 = 2e-3;
  if (run_columns) {  // an isotropic compression stage before the cyclic one
    for (int i = 0; i < 5; ++i) out << -1.0 + 0.2 * i << ",0,0,1,1,0,0,0,0\n";
  }
  for (int i = 0; i <= cycles * n; ++i) {
    const int k = i / n, j = i % n;
    const double ph = static_cast<double>(j) / n;
    const double d = h * (1.0 - std::cos(2.0 * std::numbers::pi * ph));
    const double q = h - d;
    const double gs = q / kMR + (j <= n / 2 ? kBL : -kBU) * (h * h - q * q);
    const double gamma = gamma0 + 0.5 * gamma_r - gs;
    const double e2 = gamma / 1.3, e1 = -0.3 * e2;
    out << k + ph << ",";
    if (run_columns) out << "1," << std::min(k + 1, cycles) << ",";
    out << scale << "," << scale * (1.0 + d) << "," << e1 << "," << e2;
    if (run_columns) out << "," << gamma << ",0.1";
    out << "\n";
  }
  return out.str();
}

TEST_F(CommandTest, FitWritesTheHysteresisBlockTableAndPlotForALoopsCsv) {
  Write(P("loops.csv"), LoopRows(4, 200, 1.0, false));
  const Outcome o = Ratchet("fit " + P("loops.csv") + " --out " + P("h.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  const YAML::Node h = YAML::LoadFile(P("h.yaml"))["hysteresis"];
  EXPECT_NEAR(h["B_L"]["value"].as<double>(), kBL, 1e-9);
  EXPECT_NEAR(h["B_U"]["value"].as<double>(), kBU, 1e-9);
  EXPECT_NEAR(h["M_R_fit"]["value"].as<double>(), kMR, 1e-6);
  EXPECT_TRUE(h["B_L"]["stderr"].IsDefined());
  const double a_fit = h["A_H_fit"].as<double>();
  EXPECT_NEAR(a_fit, (kBL + kBU) * std::pow(kDsigma, 3) / 6.0, 1e-12);
  EXPECT_NEAR(h["A_H_paper_eq20"].as<double>() / a_fit, 1.25, 1e-12);
  EXPECT_NEAR(h["A_H_loop"].as<double>() / a_fit, 1.0, 1e-3);
  EXPECT_EQ(h["residual_space"].as<std::string>(), "linear");
  EXPECT_EQ(h["n_points"].as<int>(), 2 * 201);  // cycles 3-4: the second half
  EXPECT_NEAR(h["fixed_M_R"]["B_L"]["value"].as<double>(), kBL, 1e-9);
  EXPECT_EQ(h["dsigma_source"].as<std::string>(), "inferred");
  const std::string table = Read(P("h_cycles.csv"));
  EXPECT_THAT(table, HasSubstr("cycle,n_points,gamma_0,gamma_R,M_R_eq14,B_L,B_L_stderr"));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 5);  // header + 4 cycles
  if (rio::GnuplotAvailable()) {
    EXPECT_TRUE(fs::exists(P("h_loop.png")));
  }
}

TEST_F(CommandTest, FitDividesPhysicalStressesByP0) {
  Write(P("loops.csv"), LoopRows(3, 200, 150.0, false));  // P0 = 150 kPa
  const Outcome o = Ratchet("fit " + P("loops.csv") + " --p0 150 --out " + P("h.yaml") + " --quiet");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NEAR(YAML::LoadFile(P("h.yaml"))["hysteresis"]["B_U"]["value"].as<double>(), kBU, 1e-9);
}

TEST_F(CommandTest, FitFillsTheRunSummaryAndKeepsEveryOtherKey) {
  const fs::path run = dir_ / "run";
  fs::create_directories(run);
  Write(run / "timeseries.csv", LoopRows(6, 200, 1.0, true));
  const std::string summary =
      "run: {steps: 123456, cycles: 6, wall_time_s: 1.5, particles: 400}\n"
      "loading:\n  P0: 200\n  stress_unit: kPa\n  dsigma: 0.14\n  mu: 0.1\n"
      "steady: {first_cycle: 3, last_cycle: 5, found: true}\n"
      "resilient: {M_R: {value: 300, stderr: 1}, zeta: {value: 0.3, stderr: 0.01}}\n"
      "permanent: {strain_rate: {value: 1.5e-06, stderr: 1e-08}, regime: ratcheting}\n"
      "hysteresis: {}\n"
      "custom_note: \"keep me: untouched\"\n";
  Write(run / "summary.yaml", summary);
  const Outcome o = Ratchet("fit " + run.string() + " --quiet");
  ASSERT_EQ(o.status, 0) << o.output;
  const YAML::Node s = YAML::LoadFile((run / "summary.yaml").string());
  EXPECT_NEAR(s["hysteresis"]["B_L"]["value"].as<double>(), kBL, 1e-9);
  EXPECT_EQ(s["hysteresis"]["dsigma_source"].as<std::string>(), "summary.yaml loading.dsigma");
  EXPECT_EQ(s["hysteresis"]["window"]["first_cycle"].as<int>(), 3);  // steady window of the run
  EXPECT_EQ(s["hysteresis"]["window"]["last_cycle"].as<int>(), 5);
  EXPECT_EQ(s["run"]["steps"].as<long>(), 123456);
  EXPECT_EQ(s["loading"]["stress_unit"].as<std::string>(), "kPa");
  EXPECT_EQ(s["permanent"]["strain_rate"]["value"].as<double>(), 1.5e-06);
  EXPECT_EQ(s["permanent"]["regime"].as<std::string>(), "ratcheting");
  EXPECT_EQ(s["custom_note"].as<std::string>(), "keep me: untouched");
  // Key order kept, hysteresis in its place.
  std::vector<std::string> keys;
  for (const auto& kv : s) keys.push_back(kv.first.as<std::string>());
  EXPECT_EQ(keys, (std::vector<std::string>{"run", "loading", "steady", "resilient", "permanent",
                                            "hysteresis", "custom_note"}));
  EXPECT_TRUE(fs::exists(run / "hysteresis.yaml"));
  EXPECT_TRUE(fs::exists(run / "hysteresis_cycles.csv"));
}

TEST_F(CommandTest, FitRejectsAMissingColumnNamingFileAndColumn) {
  Write(P("loops.csv"), "t,sigma1,sigma2,eps1\n0,1,1,0\n");
  const Outcome o = Ratchet("fit " + P("loops.csv"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr(P("loops.csv") + ":1"));
  EXPECT_THAT(o.output, HasSubstr("eps2"));
}

// AASHTO T 307 base sequences and the MEPDG model (k1, k2, k3) = (1.2, 0.6, -0.2), kPa.
std::string T307Table(double noise, unsigned seed) {
  const double pa = 101.325;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::ostringstream out;
  out.precision(17);
  out << "sigma3 [kPa],sigma_d [kPa],M_R [kPa]\n";
  for (auto [s3, sd] : std::vector<std::pair<double, double>>{
           {20.7, 20.7}, {20.7, 41.4}, {20.7, 62.1}, {34.5, 34.5}, {34.5, 68.9}, {34.5, 103.4},
           {68.9, 68.9}, {68.9, 137.9}, {68.9, 206.8}, {103.4, 68.9}, {103.4, 103.4},
           {103.4, 206.8}, {137.9, 103.4}, {137.9, 137.9}, {137.9, 275.8}}) {
    const double theta = sd + 3 * s3, tau = std::sqrt(2.0) / 3.0 * sd;
    const double mr = 1.2 * pa * std::pow(theta / pa, 0.6) * std::pow(tau / pa + 1.0, -0.2) *
                      std::exp(noise * n01(rng));
    out << s3 << "," << sd << "," << mr << "\n";
  }
  return out.str();
}

TEST_F(CommandTest, CalibrateWritesAMaterialFileExportCanRead) {
  Write(P("t307.csv"), T307Table(0.0, 1));
  const Outcome o = Ratchet("calibrate " + P("t307.csv") + " --model mepdg --out " + P("m.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  const material::MaterialFile m = material::ReadMaterialFile(P("m.yaml"));
  const material::ModelEntry* e = m.Find(models::Model::kMepdg);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->Coefficient("k1").value, 1.2, 1e-8);
  EXPECT_NEAR(e->Coefficient("k2").value, 0.6, 1e-8);
  EXPECT_NEAR(e->Coefficient("k3").value, -0.2, 1e-8);
  EXPECT_EQ(e->residual_space, "log");
  EXPECT_EQ(e->n_points, 15);
  EXPECT_EQ(e->units->ToString(), "kPa");
  EXPECT_DOUBLE_EQ(e->Constant("pa"), 101.325);
  // A second model is added beside the first.
  ASSERT_EQ(Ratchet("calibrate " + P("t307.csv") + " --model k-theta --quiet --out " + P("m.yaml")).status, 0);
  const material::MaterialFile m2 = material::ReadMaterialFile(P("m.yaml"));
  EXPECT_NE(m2.Find(models::Model::kMepdg), nullptr);
  EXPECT_NE(m2.Find(models::Model::kKTheta), nullptr);
}

TEST_F(CommandTest, CalibrateConvertsTheNormalisingStressToTheUnits) {
  // Same data in MPa: the MEPDG k's are dimensionless and must not change.
  std::istringstream in(T307Table(0.0, 1));
  std::ostringstream mpa;
  mpa.precision(17);
  std::string line;
  std::getline(in, line);
  mpa << "sigma3,sigma_d,M_R\n";  // unlabelled: the unit is --units MPa
  while (std::getline(in, line)) {
    double a, b, c;
    char comma;
    std::istringstream row(line);
    row >> a >> comma >> b >> comma >> c;
    mpa << a / 1000 << "," << b / 1000 << "," << c / 1000 << "\n";
  }
  Write(P("mpa.csv"), mpa.str());
  const Outcome o =
      Ratchet("calibrate " + P("mpa.csv") + " --model mepdg --units MPa --quiet --out " + P("m.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  const material::MaterialFile file = material::ReadMaterialFile(P("m.yaml"));
  const material::ModelEntry* e = file.Find(models::Model::kMepdg);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->Coefficient("k1").value, 1.2, 1e-8);
  EXPECT_NEAR(e->Constant("pa"), 0.101325, 1e-15);
}

TEST_F(CommandTest, CalibrateRefusesASingleConfiningStressUnlessForced) {
  Write(P("one.csv"), "sigma3,sigma_d,M_R\n34.5,20,110\n34.5,40,130\n34.5,60,152\n34.5,80,171\n34.5,100,190\n");
  const Outcome refused = Ratchet("calibrate " + P("one.csv") + " --model mepdg --units kPa --out " + P("m.yaml"));
  EXPECT_NE(refused.status, 0);
  EXPECT_THAT(refused.output, HasSubstr("mepdg fit refused: collinear predictors: a single confining stress"));
  EXPECT_FALSE(fs::exists(P("m.yaml")));  // nothing written
  const Outcome forced =
      Ratchet("calibrate " + P("one.csv") + " --model mepdg --units kPa --force --quiet --out " + P("m.yaml"));
  ASSERT_EQ(forced.status, 0) << forced.output;
  const material::MaterialFile file = material::ReadMaterialFile(P("m.yaml"));
  const material::ModelEntry* e = file.Find(models::Model::kMepdg);
  ASSERT_NE(e, nullptr);
  ASSERT_FALSE(e->warnings.empty());
  EXPECT_THAT(e->warnings[0], HasSubstr("forced: collinear predictors: a single confining stress"));
}

TEST_F(CommandTest, CalibrateRefusesTooFewPoints) {
  Write(P("few.csv"), "sigma3,sigma_d,M_R\n20,20,100\n40,60,150\n80,120,200\n");
  const Outcome o = Ratchet("calibrate " + P("few.csv") + " --model mepdg --units kPa --force --out " + P("m.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("too few points: 3 observations for 3 free parameters"));
  EXPECT_FALSE(fs::exists(P("m.yaml")));
}

struct BadTable {
  std::string name, text, expected;
};

class CalibrateBadTable : public CommandTest, public ::testing::WithParamInterface<BadTable> {};

TEST_P(CalibrateBadTable, NamesFileRowAndColumn) {
  const BadTable& b = GetParam();
  Write(P("t.csv"), b.text);
  const Outcome o = Ratchet("calibrate " + P("t.csv") + " --model k-theta --units kPa --out " + P("m.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr(P("t.csv") + b.expected)) << o.output;
  EXPECT_FALSE(fs::exists(P("m.yaml")));
}

INSTANTIATE_TEST_SUITE_P(
    Tables,
    CalibrateBadTable,
    ::testing::Values(
        BadTable{"MissingColumn", "sigma3,sigma_d\n20,20\n", ":1: missing column 'M_R'"},
        BadTable{"NonNumeric", "sigma3,sigma_d,M_R\n20,20,100\n20,4o,120\n", ":3:2: column 'sigma_d': not a number, got '4o'"},
        BadTable{"NaN", "sigma3,sigma_d,M_R\n20,20,nan\n", ":2:3: column 'M_R': must be"},
        BadTable{"NegativeStress", "# comment line\nsigma3,sigma_d,M_R\n20,20,100\n-5,20,100\n",
                 ":4:1: column 'sigma3': must be >= 0, got -5"},
        BadTable{"ZeroModulus", "sigma3,sigma_d,M_R\n20,20,0\n", ":2:3: column 'M_R': must be > 0"},
        BadTable{"ZeroDeviator", "sigma3,sigma_d,M_R\n20,20,100\n20,0,90\n", ":3:2: column 'sigma_d': must be > 0"}),
    [](const auto& test_info) { return test_info.param.name; });

// A DEM run directory's summary.yaml (docs/design.md §8) with the keys calibration reads.
void WriteRun(const fs::path& dir, double p0_kpa, double dsigma, double mr_p0, double zeta,
              double rate, double mu, double kt, double p0_over_kn) {
  fs::create_directories(dir);
  std::ostringstream s;
  s.precision(17);
  s << "run: {steps: 1, cycles: 100, wall_time_s: 1, particles: 400}\n"
    << "loading: {P0: " << p0_kpa << ", stress_unit: kPa, P0_over_kn: " << p0_over_kn
    << ", dsigma: " << dsigma << ", mu: " << mu << ", kt_over_kn: " << kt << "}\n"
    << "steady: {first_cycle: 50, last_cycle: 100, found: true}\n"
    << "resilient: {M_R: {value: " << mr_p0 << ", stderr: 1}, zeta: {value: " << zeta
    << ", stderr: 0.01}}\n"
    << "permanent: {strain_rate: {value: " << rate << ", stderr: 1e-9}, regime: ratcheting}\n"
    << "hysteresis: {}\n";
  Write(dir / "summary.yaml", s.str());
}

TEST_F(CommandTest, CalibrateReadsRunDirectoriesWithThe2DMapping) {
  // k-theta with theta = (2 + dsigma) P0 (docs/calibration.md): M_R = k (theta/pa)^n [kPa].
  const double k = 5.0e4, n = 0.34, pa = 101.325;
  std::string dirs;
  int i = 0;
  for (double p0 : {50.0, 100.0, 200.0, 400.0}) {
    for (double ds : {0.1, 0.2}) {
      const double mr_kpa = k * std::pow((2.0 + ds) * p0 / pa, n);
      const fs::path d = dir_ / std::string("run").append(std::to_string(i++));
      WriteRun(d, p0, ds, mr_kpa / p0, 0.3 + ds, 1e-6 * ds * ds * ds, 0.1, 0.5, p0 * 1e-5);
      dirs += ' ';
      dirs += d.string();
    }
  }
  Outcome o = Ratchet("calibrate" + dirs + " --model k-theta --quiet --out " + P("m.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  const material::MaterialFile file = material::ReadMaterialFile(P("m.yaml"));
  const material::ModelEntry* e = file.Find(models::Model::kKTheta);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->Coefficient("k").value / k, 1.0, 1e-8);
  EXPECT_NEAR(e->Coefficient("n").value, n, 1e-8);
  EXPECT_THAT(e->theta_definition, HasSubstr("(2 + dsigma) P0"));
  EXPECT_EQ(e->stress_basis, models::StressBasis::kBiaxial2d);
  // A 2D law is refused by a triaxial design card, and exported with a named mapping: with
  // mean-stress, K1 (psi) = k c^-n eta^-n in psi, c = 3/2.
  o = Ratchet("export " + P("m.yaml") + " --format kenlayer --poisson 0.3");
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("fitted in the biaxial-2d"));
  o = Ratchet("export " + P("m.yaml") + " --format kenlayer --poisson 0.3 --stress-mapping mean-stress --out " +
              P("k.txt"));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(Read(P("k.txt")), HasSubstr("stress_mapping = \"mean-stress: out-of-plane stress"));
  // The same run directory twice would count twice: refused.
  const std::string first = dirs.substr(1, dirs.find(' ', 1) - 1);
  o = Ratchet("calibrate" + dirs + " " + first + " --model k-theta --quiet --out " + P("m2.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("is given twice"));

  // zeta(dsigma) at two dsigma values only: a quadratic is refused, and the file keeps k-theta.
  o = Ratchet("calibrate" + dirs + " --model poisson-poly --quiet --out " + P("m.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("too few distinct x values: 2"));
  EXPECT_NE(material::ReadMaterialFile(P("m.yaml")).Find(models::Model::kKTheta), nullptr);
}

TEST_F(CommandTest, CalibrateFitsTheStrainRateLawOverRuns) {
  std::string dirs;
  int i = 0;
  for (double ds : {0.1, 0.15, 0.2, 0.3}) {
    for (double mu : {0.1, 0.2, 0.4}) {
      const fs::path d = dir_ / std::string("run").append(std::to_string(i++));
      WriteRun(d, 100.0, ds, 300.0, 0.3, 0.05 * 1e-3 * std::pow(ds, 3) * std::pow(mu, -2), mu, 0.5, 1e-3);
      dirs += ' ';
      dirs += d.string();
    }
  }
  const Outcome o = Ratchet("calibrate" + dirs + " --model strain-rate --quiet --out " + P("m.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  const material::MaterialFile file = material::ReadMaterialFile(P("m.yaml"));
  const material::ModelEntry* e = file.Find(models::Model::kStrainRate);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->Info().form_name, "combined");
  EXPECT_NEAR(e->Coefficient("exp_dsigma").value, 3.0, 1e-8);
  EXPECT_NEAR(e->Coefficient("exp_mu").value, -2.0, 1e-8);
  EXPECT_EQ(e->Coefficient("exp_p0").value, 0.0);  // P0/k_n constant: not fitted, held at 0
  EXPECT_THAT(e->warnings[0], HasSubstr("held at 0"));
}

// A run whose summary.yaml has M_R: {value: ~, reason: ...} (app/run/summary.cc) did not measure
// it: calibrate leaves it out naming the run and the reason, like a run whose rate is not steady,
// and refuses when no run is left (issue 12; it used to say "missing required key 'value'").
TEST_F(CommandTest, CalibrateLeavesOutARunWhoseResultWasNotMeasuredAndSaysWhy) {
  const double k = 5.0e4, n = 0.34, pa = 101.325;
  std::string dirs;
  int i = 0;
  for (double p0 : {50.0, 100.0, 200.0}) {
    for (double ds : {0.1, 0.2}) {
      const fs::path d = dir_ / std::string("run").append(std::to_string(i++));
      WriteRun(d, p0, ds, k * std::pow((2.0 + ds) * p0 / pa, n) / p0, 0.3, 1e-6, 0.1, 0.5, 1e-3);
      dirs += ' ' + d.string();
    }
  }
  const fs::path short_run = dir_ / "short";
  WriteRun(short_run, 100.0, 0.1, 1.0, 0.3, 1e-6, 0.1, 0.5, 1e-3);
  std::string text = Read(short_run / "summary.yaml");
  const std::string why = "only 2 cycles: at least 4 are needed for a steady window";
  const std::size_t at = text.find("M_R: {value: 1, stderr: 1}");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 26, "M_R: {value: ~, stderr: ~, reason: \"" + why + "\"}");
  Write(short_run / "summary.yaml", text);

  Outcome o = Ratchet("calibrate" + dirs + " " + short_run.string() +
                      " --model k-theta --quiet --out " + P("m.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr(short_run.string() + " left out: resilient.M_R was not measured"));
  EXPECT_THAT(o.output, HasSubstr(why));
  EXPECT_THAT(o.output, Not(HasSubstr("missing required key")));
  const material::MaterialFile file = material::ReadMaterialFile(P("m.yaml"));
  const material::ModelEntry* e = file.Find(models::Model::kKTheta);
  ASSERT_NE(e, nullptr);
  ASSERT_TRUE(e->n_points.has_value());
  EXPECT_EQ(*e->n_points, 6);  // the six measured runs
  EXPECT_NEAR(e->Coefficient("k").value / k, 1.0, 1e-8);

  // Only the unmeasured run: refused, nothing written.
  o = Ratchet("calibrate " + short_run.string() + " --model mr-poly --quiet --out " + P("m2.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("no run has a measured M_R to fit"));
  EXPECT_THAT(o.output, HasSubstr(why));
  EXPECT_FALSE(fs::exists(P("m2.yaml")));
}

TEST_F(CommandTest, CalibrateRefusesMixedInputs) {
  Write(P("t.csv"), T307Table(0.0, 1));
  WriteRun(dir_ / "run", 100, 0.1, 300, 0.3, 1e-6, 0.1, 0.5, 1e-3);
  const Outcome o = Ratchet("calibrate " + P("t.csv") + " " + (dir_ / "run").string() +
                            " --model mepdg --out " + P("m.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("inputs mix table CSVs and run directories"));
}

TEST_F(CommandTest, CalibrateTablesNeedAUnitAndReadTheLabConventions) {
  // No unit in the header and no --units: refused, saying how to give it.
  Write(P("u.csv"), "sigma3,sigma_d,M_R\n20,20,100\n40,60,150\n80,120,200\n100,100,220\n");
  Outcome o = Ratchet("calibrate " + P("u.csv") + " --model k-theta --out " + P("m.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("no stress unit"));
  EXPECT_THAT(o.output, HasSubstr("--units kPa|MPa|psi"));
  EXPECT_FALSE(fs::exists(P("m.yaml")));
  // The same table in psi with "[psi]" headers: the MEPDG k's are those of the kPa table.
  std::istringstream in(T307Table(0.0, 1));
  std::ostringstream psi, euro;
  psi.precision(17);
  euro.precision(17);
  std::string line;
  std::getline(in, line);
  psi << "# machine export\nConfining Pressure (psi),Deviator Stress (psi),Resilient Modulus (psi)\n";
  euro << "Probe;1\nsigma3 [kPa];sigma_d [kPa];M_R [kPa]\n";
  while (std::getline(in, line)) {
    double a, b, c;
    char comma;
    std::istringstream row(line);
    row >> a >> comma >> b >> comma >> c;
    const double f = 6.894757293168361;
    psi << a / f << "," << b / f << "," << c / f << "\n";
    std::ostringstream r;
    r.precision(17);
    r << a << ";" << b << ";" << c;
    std::string t = r.str();
    for (char& ch : t) ch = ch == '.' ? ',' : ch;
    euro << t << "\n";
  }
  Write(P("psi.csv"), psi.str());
  o = Ratchet("calibrate " + P("psi.csv") + " --model mepdg --quiet --out " + P("p.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  const material::MaterialFile pf = material::ReadMaterialFile(P("p.yaml"));
  const material::ModelEntry* e = pf.Find(models::Model::kMepdg);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->units->ToString(), "psi");
  EXPECT_NEAR(e->Coefficient("k1").value, 1.2, 1e-8);
  // Exact synthetic data: arithmetic R2 = 1 and Se/Sy = 0 to rounding; the two plots beside it.
  EXPECT_NEAR(*e->r2_arithmetic, 1.0, 1e-12);
  EXPECT_NEAR(*e->se_over_sy, 0.0, 1e-6);
  if (rio::GnuplotAvailable()) {
    EXPECT_TRUE(fs::exists(P("p_mepdg.png")));
    EXPECT_TRUE(fs::exists(P("p_mepdg_predicted.png")));
  }
  EXPECT_NEAR(e->Coefficient("k3").value, -0.2, 1e-8);
  // ';' and decimal commas: a hint without the options, the same fit with them.
  Write(P("euro.csv"), euro.str());
  o = Ratchet("calibrate " + P("euro.csv") + " --model mepdg --quiet --out " + P("e.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("give --delimiter ;"));
  o = Ratchet("calibrate " + P("euro.csv") + " --model mepdg --delimiter ';' --decimal , --quiet --out " + P("e.yaml"));
  ASSERT_EQ(o.status, 0) << o.output;
  const material::MaterialFile ef = material::ReadMaterialFile(P("e.yaml"));
  EXPECT_NEAR(ef.Find(models::Model::kMepdg)->Coefficient("k1").value, 1.2, 1e-8);
  // A header unit that contradicts --units is an error.
  o = Ratchet("calibrate " + P("psi.csv") + " --model mepdg --units kPa --quiet --out " + P("x.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("labelled psi but --units kPa was given"));
  // The same table twice: refused.
  o = Ratchet("calibrate " + P("psi.csv") + " " + P("psi.csv") + " --model mepdg --quiet --out " + P("x.yaml"));
  EXPECT_NE(o.status, 0);
  EXPECT_THAT(o.output, HasSubstr("is given twice"));
}

}  // namespace
