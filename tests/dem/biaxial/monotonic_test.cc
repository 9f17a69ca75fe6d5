// The monotonic (strain-controlled) stage of the biaxial lab against cases with a known answer:
// the small-strain modulus of a square lattice and the failure stress ratio of a hexagonal
// crystal, both in closed form from the contact law; plus bit-identical resume inside the
// stage and the quasi-static refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "dem/biaxial/driver.h"
#include "tests/dem/biaxial/stop_at_checkpoint.h"
#include "dem/biaxial/monotonic_analysis.h"

namespace biaxial {
namespace {

namespace fs = std::filesystem;

constexpr double kR = 1e-3;  // lattice disk radius [m]

// A particle CSV in a temporary file, removed with the object.
class LatticeFile {
 public:
  explicit LatticeFile(const std::string& name) {
    path_ = (fs::temp_directory_path() /
             ("ratchet_" + name + "_" + std::to_string(::getpid()) + ".csv"))
                .string();
    out_.open(path_);
    out_ << "x,y,radius\n";
    out_.precision(17);
  }
  ~LatticeFile() { std::remove(path_.c_str()); }
  void Disk(double x, double y) { out_ << x << ',' << y << ',' << kR << '\n'; }
  const std::string& Close() {
    out_.close();
    return path_;
  }

 private:
  std::string path_;
  std::ofstream out_;
};

// A lattice scene: Hooke contacts (f_n = k_n delta, like the walls' Eq. 9), quick damping so the
// compression settles, then strain-controlled loading at a rate far inside the quasi-static
// bound.
BiaxialDef LatticeScene(const std::string& file, double friction, double axial_strain) {
  BiaxialDef d = DefaultBiaxial();
  d.sample.particle_file = file;
  d.sample.mean_radius = kR;
  d.material.normal_law = dem::NormalLaw::kHooke;
  d.material.friction = friction;
  d.material.normal_damping_time = 20;
  d.material.tangential_damping_time = 20;
  d.material.wall_damping_time = 20;
  d.stages.resize(2);
  d.stages[1].kind = StageKind::kMonotonic;
  d.stages[1].name = "monotonic";
  d.stages[1].strain_rate = 1e-6;  // I = 1.1e-4 at P0 = 1e-4 k_n
  d.stages[1].axial_strain = axial_strain;
  d.stages[1].samples = 400;
  return d;
}

TEST(MonotonicStage, TheInitialModulusOfASquareLatticeIsThatOfItsSpringColumns) {
  // m columns of n disks on a square lattice between the walls. Under vertical compression each
  // column is n + 1 linear springs k_n in series (n - 1 disk-disk contacts, two wall contacts),
  // and nothing else moves: by symmetry the disks slide straight down, with no tangential
  // displacement and no lateral strain. A column shortened by dH carries dF = k_n dH / (n + 1),
  // so with the box W x H0 at the start of the stage
  //   d sigma_2 / d eps_a = m k_n H0 / ((n + 1) W)  [N/m],
  // exactly, for any preload (the springs are linear). In units of P0: / (P0_over_kn k_n).
  const int m = 4, n = 6;
  LatticeFile f("square");
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) f.Disk(kR + 2 * kR * i, kR + 2 * kR * j);
  }
  BiaxialDef d = LatticeScene(f.Close(), 0.5, 1e-3);
  d.stages[1].strain_rate = 2e-7;
  ASSERT_TRUE(d.Validate().empty()) << d.Validate().front();
  BiaxialTest test(d);
  ASSERT_TRUE(test.Run(nullptr));
  const std::vector<MonotonicPoint> pts = LastMonotonicStage(test.monotonic_points());
  ASSERT_GE(pts.size(), 400u);
  // The box at the start of the stage: back from the first point's strains is not needed; the
  // lateral wall keeps W (no lateral strain) and the stage's strain is measured from H0.
  const double H0 = test.Ly() / (1.0 - pts.back().eps_a);
  const double W = test.Lx();
  const double closed_form = m * H0 / ((n + 1) * W) / d.p0_over_kn;  // [P0]
  const MonotonicResult r = AnalyseMonotonic(pts);
  ASSERT_TRUE(std::isfinite(r.initial_modulus.value)) << r.initial_modulus_reason;
  EXPECT_NEAR(r.initial_modulus.value / closed_form, 1.0, 2e-3)
      << r.initial_modulus.value << " against " << closed_form;
  // The lateral strain stays zero and sigma_1 at P0: eps_v = eps_a.
  EXPECT_NEAR(pts.back().eps_v, pts.back().eps_a, 1e-3 * pts.back().eps_a);
  EXPECT_LT(r.sigma1_error_max, 1e-3);
  // The strain reached is the stage's, to the rounding of the step count.
  EXPECT_NEAR(r.axial_strain, 1e-3, 1e-9);
  // A linear response has no peak: none is reported, and E50 follows it.
  EXPECT_FALSE(std::isfinite(r.friction_angle_peak));
  EXPECT_NE(r.peak_reason.find("no peak"), std::string::npos) << r.peak_reason;
  EXPECT_FALSE(std::isfinite(r.E50));
}

// The hexagonal crystal of equal disks, rows horizontal, loaded vertically: the contacts at
// +-60 deg carry the load and the horizontal ones open. With the horizontal contact force H and
// an inclined contact's normal and tangential forces N, T (|T| <= mu N), force balance over a
// horizontal and a vertical cut of the lattice (row spacing sqrt(3) R, disk spacing 2 R) gives
//   sigma_2 = (sqrt(3) N + T) / (2 R),   sigma_1 = (N - sqrt(3) T + 2 H) / (2 sqrt(3) R),
// so the largest ratio the crystal carries is at H = 0, T = mu N:
//   (sigma_2 / sigma_1)_max = sqrt(3) (sqrt(3) + mu) / (1 - sqrt(3) mu) = tan 60 tan(60 + phi_mu),
// phi_mu = atan(mu): Rowe's (1962, Proc. R. Soc. A 269, 500) stress ratio of a regular packing
// sliding on planes at 60 deg. With sigma_1 held, sin phi_peak = (R - 1) / (R + 1). The
// triangulated lattice is rigid while H > 0, so nothing fails earlier.
double HexagonalPeakAngle(double mu) {
  const double ratio = std::sqrt(3.0) * (std::sqrt(3.0) + mu) / (1.0 - std::sqrt(3.0) * mu);
  return std::asin((ratio - 1.0) / (ratio + 1.0)) * 180.0 / M_PI;
}

MonotonicResult HexagonalCrystal(double mu, BiaxialDef* scene = nullptr) {
  // Even rows: 6 disks at x = R, 3R, ..., touching both side walls; odd rows: 5 disks at
  // x = 2R, ..., 10R; 7 rows (even at the bottom and the top wall).
  const int m = 6, rows = 7;
  LatticeFile f("hexagonal");
  for (int j = 0; j < rows; ++j) {
    const int count = j % 2 == 0 ? m : m - 1;
    for (int i = 0; i < count; ++i) {
      f.Disk((j % 2 == 0 ? kR : 2 * kR) + 2 * kR * i, kR + std::sqrt(3.0) * kR * j);
    }
  }
  BiaxialDef d = LatticeScene(f.Close(), mu, 0.01);
  if (scene) *scene = d;
  EXPECT_TRUE(d.Validate().empty());
  BiaxialTest test(d);
  EXPECT_TRUE(test.Run(nullptr));
  return AnalyseMonotonic(LastMonotonicStage(test.monotonic_points()));
}

TEST(MonotonicStage, AHexagonalCrystalFailsAtItsClosedFormStressRatio) {
  EXPECT_NEAR(HexagonalPeakAngle(0.0), 30.0, 1e-12);  // sigma_2 = 3 sigma_1 without friction
  // Frictionless: the crystal carries sigma_2 = 3 sigma_1 until the horizontal contacts open,
  // then flows. The tolerance: the lattice angle has changed by the strain up to the peak
  // (eps_a ~ 6e-4, eps_l ~ -1e-3: tan beta falls by 1.7e-3, phi by 0.09 deg), and the servo's
  // sigma_1 swings by +- 0.5 % as the crystal dilates (+- 0.13 deg in phi).
  const MonotonicResult smooth = HexagonalCrystal(0.0);
  ASSERT_TRUE(std::isfinite(smooth.friction_angle_peak)) << smooth.peak_reason;
  EXPECT_NEAR(smooth.friction_angle_peak, 30.0, 0.25);
  EXPECT_LT(smooth.axial_strain_at_peak, 2e-3);  // in the elastic range (strains ~ P0 / k_n)
  // It dilates as the rows ride over each other at the contact angle beta (60 deg at the start):
  // d eps_l = -tan^2(beta) d eps_a, so sin psi = -d eps_v / d gamma = -cos(2 beta), psi =
  // 2 beta - 90 = 30 deg; over the final window (eps_a ~ 0.009, 0.0084 past the peak) beta has
  // fallen by tan(beta) 0.0084 rad = 0.83 deg, so psi to 28.3 deg (to 1 deg: the contacts'
  // elastic strain is not in this geometry).
  EXPECT_NEAR(smooth.dilatancy_angle_residual.value, 28.3, 1.0)
      << smooth.dilatancy_residual_reason;
  // With friction mu = 0.1 the crystal is stronger, but below Rowe's bound: that bound holds
  // disks that cannot rotate, and these can (a rolling row needs no sliding at its contacts:
  // measured 34.7 deg against 35.9).
  const MonotonicResult rough = HexagonalCrystal(0.1);
  ASSERT_TRUE(std::isfinite(rough.friction_angle_peak)) << rough.peak_reason;
  EXPECT_GT(rough.friction_angle_peak, smooth.friction_angle_peak + 3.0);
  EXPECT_LT(rough.friction_angle_peak, HexagonalPeakAngle(0.1));
}

TEST(MonotonicStage, ACheckpointInsideTheStageResumesBitForBit) {
  BiaxialDef d = DefaultBiaxial();
  d.sample.particles = 64;
  d.stages.resize(2);
  d.stages[1].kind = StageKind::kMonotonic;
  d.stages[1].strain_rate = 4e-6;
  d.stages[1].axial_strain = 0.004;
  d.stages[1].samples = 100;
  StageDef hold;
  hold.kind = StageKind::kHold;
  hold.duration = 200;
  d.stages.push_back(hold);  // the top wall goes back to stress control after the stage
  ASSERT_TRUE(d.Validate().empty()) << d.Validate().front();

  BiaxialTest straight(d);
  ASSERT_TRUE(straight.Run(nullptr));
  ASSERT_EQ(straight.stage_ends().size(), 3u);
  EXPECT_EQ(straight.world().wall(3).motion, dem::WallMotion::kMobile);

  // Checkpoints: the compression's end, then every tenth of the monotonic stage.
  using Stop = testing::StopAtCheckpoint;
  for (int after : {1, 4}) {
    BiaxialTest first(d);
    Stop stop(after);
    ASSERT_FALSE(first.Run(&stop));
    EXPECT_EQ(first.current_stage(), 1);
    if (after > 1) {
      EXPECT_EQ(first.world().wall(3).motion, dem::WallMotion::kPrescribed);
    }
    BiaxialTest resumed(d);
    resumed.Restore(stop.blob);
    ASSERT_TRUE(resumed.Run(nullptr));
    EXPECT_EQ(resumed.StateHash(), straight.StateHash()) << "stopped after checkpoint " << after;
    ASSERT_EQ(resumed.monotonic_points().size(), straight.monotonic_points().size());
    for (std::size_t k = 0; k < straight.monotonic_points().size(); ++k) {
      EXPECT_EQ(resumed.monotonic_points()[k].q, straight.monotonic_points()[k].q);
      EXPECT_EQ(resumed.monotonic_points()[k].eps_v, straight.monotonic_points()[k].eps_v);
    }
  }
}

TEST(MonotonicStage, ARateThatIsNotQuasiStaticIsRefused) {
  BiaxialDef d = DefaultBiaxial();
  d.stages.resize(2);
  d.stages[1].kind = StageKind::kMonotonic;
  d.stages[1].axial_strain = 0.05;
  // I = 2 rate / sqrt(pi P0/k_n) = 113 rate at P0 = 1e-4 k_n.
  EXPECT_NEAR(InertialNumber(1e-5, 1e-4), 2e-5 / std::sqrt(M_PI * 1e-4), 1e-18);
  d.stages[1].strain_rate = 1e-4;  // I = 1.1e-2
  auto problems = d.Validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("loading.stages[1].strain_rate: is not quasi-static", 0), 0u)
      << problems[0];
  EXPECT_NE(problems[0].find("at most 8.86"), std::string::npos) << problems[0];
  // A bound the user raises knowingly lets it run (and the summary records the bound).
  d.stages[1].max_inertial_number = 2e-2;
  EXPECT_TRUE(d.Validate().empty());
  d.stages[1].strain_rate = 8e-6;  // I = 9e-4 under the default bound
  d.stages[1].max_inertial_number = 1e-3;
  EXPECT_TRUE(d.Validate().empty());
  // Fewer steps than samples, and a strain out of range.
  d.stages[1].axial_strain = 1e-6;
  problems = d.Validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("loading.stages[1].samples"), std::string::npos) << problems[0];
  d.stages[1].axial_strain = 1.5;
  EXPECT_NE(d.Validate().front().find("loading.stages[1].axial_strain: must be in (0, 1)"),
            std::string::npos);
}

}  // namespace
}  // namespace biaxial
