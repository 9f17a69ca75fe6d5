// NIST StRD nonlinear regression (data/nist/*.dat, public domain; see data/nist/README.md):
// CurveFitProblem must reproduce the certified parameters and their certified standard deviations
// from both NIST starting points. Scored like Ceres' examples/nist.cc by the log relative error
//   LRE = -log10(|estimate - certified| / |certified|),
// required >= 6 (six significant digits) for every parameter and every standard deviation.
//
// The standard deviations are those of the unweighted fit with the noise level estimated from the
// residuals: sqrt(s^2 [J'J]^-1_ii), s^2 = RSS / (N - p). So this also checks the s^2 scaling of
// Ceres' covariance (calibration/curve_fit.h, "Background").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "calibration/curve_fit.h"

namespace calib {
namespace {

struct NistProblem {
  std::string name;
  std::vector<std::vector<double>> starts;  // starts[k][i]: start k+1 of parameter i
  std::vector<double> certified;
  std::vector<double> certified_sd;
  double certified_rss = 0.0;
  std::vector<double> x, y;
};

// Reads a NIST StRD .dat file: the "bN = start1 start2 certified sd" lines, the residual sum of
// squares, and the "y x" rows that follow the "Data:  y  x" header.
NistProblem ReadNist(const std::string& name) {
  const std::string path = std::string(RATCHET_SOURCE_DIR) + "/data/nist/" + name + ".dat";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  NistProblem p;
  p.name = name;
  p.starts.resize(2);
  std::string line;
  bool in_data = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream is(line);
    std::string first;
    is >> first;
    if (in_data) {
      double y = 0.0, x = 0.0;
      std::istringstream row(line);
      if (row >> y >> x) {
        p.y.push_back(y);
        p.x.push_back(x);
      }
      continue;
    }
    if (first.size() >= 2 && first[0] == 'b' && std::isdigit(static_cast<unsigned char>(first[1]))) {
      std::string eq;
      double s1 = 0.0, s2 = 0.0, c = 0.0, sd = 0.0;
      if (is >> eq >> s1 >> s2 >> c >> sd && eq == "=") {
        p.starts[0].push_back(s1);
        p.starts[1].push_back(s2);
        p.certified.push_back(c);
        p.certified_sd.push_back(sd);
      }
    } else if (line.find("Residual Sum of Squares:") != std::string::npos) {
      p.certified_rss = std::stod(line.substr(line.find(':') + 1));
    } else if (first == "Data:" && line.find(" y ") != std::string::npos &&
               line.find(" x") != std::string::npos && line.find("Response") == std::string::npos) {
      in_data = true;
    }
  }
  return p;
}

// NIST models y = f(x; b), written from the equations printed in each file. Grouped by the
// number of parameters kP so that no instantiation indexes past its parameter block.
template <int kP, typename T>
T Model(const std::string& name, const T* b, double x) {
  using std::exp;
  using std::pow;
  if constexpr (kP == 2) {
    if (name == "Misra1a") return b[0] * (1.0 - exp(-b[1] * x));
    if (name == "Misra1b") return b[0] * (1.0 - pow(1.0 + b[1] * x / 2.0, -2.0));
    if (name == "DanWood") return b[0] * pow(T(x), b[1]);
  } else if constexpr (kP == 3) {
    if (name == "Eckerle4") {
      return (b[0] / b[1]) * exp(-0.5 * ((x - b[2]) / b[1]) * ((x - b[2]) / b[1]));
    }
    if (name == "Rat42") return b[0] / (1.0 + exp(b[1] - b[2] * x));
    if (name == "Bennett5") return b[0] * pow(b[1] + x, -1.0 / b[2]);
  } else if constexpr (kP == 4) {
    if (name == "MGH09") return b[0] * (x * x + x * b[1]) / (x * x + x * b[2] + b[3]);
    if (name == "Rat43") return b[0] / pow(1.0 + exp(b[1] - b[2] * x), 1.0 / b[3]);
  } else if constexpr (kP == 7) {
    if (name == "Thurber") {
      return (b[0] + b[1] * x + b[2] * x * x + b[3] * x * x * x) /
             (1.0 + b[4] * x + b[5] * x * x + b[6] * x * x * x);
    }
  }
  ADD_FAILURE() << "no " << kP << "-parameter model for " << name;
  return T(0.0);
}

template <int kP>
struct NistResidual {
  NistResidual(std::string name, double x, double y) : name_(std::move(name)), x_(x), y_(y) {}
  template <typename T>
  bool operator()(const T* const b, T* r) const {
    r[0] = y_ - Model<kP>(name_, b, x_);
    return true;
  }
  std::string name_;
  double x_, y_;
};

template <int kP>
CurveFitResult SolveNist(const NistProblem& p, int start) {
  std::vector<std::string> names;
  for (int i = 0; i < kP; ++i) {
    std::string name = "b";  // (not "b" + to_string: GCC 12 -Wrestrict false positive)
    name += std::to_string(i + 1);
    names.push_back(name);
  }
  CurveFitProblem problem(names, p.starts[start]);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    problem.AddObservation(new ceres::AutoDiffCostFunction<NistResidual<kP>, 1, kP>(
                               new NistResidual<kP>(p.name, p.x[i], p.y[i])),
                           p.y[i]);
  }
  CurveFitOptions options;
  return problem.Solve(options);
}

double Lre(double estimate, double certified) {
  const double rel = std::abs(estimate - certified) / std::abs(certified);
  return rel == 0.0 ? 16.0 : -std::log10(rel);
}

constexpr double kMinLre = 6.0;  // six significant digits (issue 4)

struct Case {
  std::string name;
  int num_parameters;
  int num_observations;
};

class NistCertified : public ::testing::TestWithParam<std::tuple<Case, int>> {};

TEST_P(NistCertified, ReproducesParametersAndStandardDeviations) {
  const auto& [c, start] = GetParam();
  const NistProblem p = ReadNist(c.name);
  ASSERT_EQ(static_cast<int>(p.certified.size()), c.num_parameters) << c.name;
  ASSERT_EQ(static_cast<int>(p.x.size()), c.num_observations) << c.name;
  CurveFitResult r;
  switch (c.num_parameters) {
    case 2: r = SolveNist<2>(p, start); break;
    case 3: r = SolveNist<3>(p, start); break;
    case 4: r = SolveNist<4>(p, start); break;
    case 7: r = SolveNist<7>(p, start); break;
    default: FAIL() << "unexpected parameter count";
  }
  ASSERT_TRUE(r.accepted) << c.name << " start " << start + 1 << ": " << r.refusal << "\n"
                          << r.summary.FullReport();
  ASSERT_TRUE(r.covariance_available);
  EXPECT_GE(Lre(r.residual_variance * (r.num_residuals - r.num_parameters), p.certified_rss),
            kMinLre)
      << "residual sum of squares";
  for (int i = 0; i < c.num_parameters; ++i) {
    EXPECT_GE(Lre(r.parameters[i], p.certified[i]), kMinLre)
        << c.name << " start " << start + 1 << " b" << i + 1 << " = " << r.parameters[i]
        << ", certified " << p.certified[i];
    EXPECT_GE(Lre(r.standard_errors[i], p.certified_sd[i]), kMinLre)
        << c.name << " start " << start + 1 << " sd(b" << i + 1 << ") = " << r.standard_errors[i]
        << ", certified " << p.certified_sd[i];
  }
  EXPECT_EQ(r.num_residuals, c.num_observations);
  EXPECT_EQ(r.residual_space, ResidualSpace::kLinear);
}

// Lower (Misra1a, Misra1b, DanWood), average (none needed here) and higher difficulty
// (Thurber, MGH09, Eckerle4, Rat42, Rat43, Bennett5) problems of the StRD.
INSTANTIATE_TEST_SUITE_P(StRD,
                         NistCertified,
                         ::testing::Combine(::testing::Values(Case{"Misra1a", 2, 14},
                                                              Case{"Misra1b", 2, 14},
                                                              Case{"DanWood", 2, 6},
                                                              Case{"Thurber", 7, 37},
                                                              Case{"MGH09", 4, 11},
                                                              Case{"Eckerle4", 3, 35},
                                                              Case{"Rat42", 3, 9},
                                                              Case{"Rat43", 4, 15},
                                                              Case{"Bennett5", 3, 154}),
                                            ::testing::Values(0, 1)),
                         [](const auto& test_info) {
                           return std::get<0>(test_info.param).name + "_Start" +
                                  std::to_string(std::get<1>(test_info.param) + 1);
                         });

}  // namespace
}  // namespace calib
