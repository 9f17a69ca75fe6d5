// tests/dem/measurements_test.cc
// Contact queries and Love-Weber stress: for a packing at rest in a box of fixed walls, the
// average stress over the box (pairs + wall contacts) equals wall force per length,
// sigma_xx = F_right / H and sigma_yy = F_top / W (static equilibrium of every disk).
#include "dem/measurements.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dem/stability.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

TEST(LoveWeberStress, EqualsWallForcePerLengthAtRest) {
  // Compressed by two stress-controlled walls (right, top) to P = 20 N/m, then at rest.
  testing::PackingScene s = testing::MakeLatticePacking(36, 9, 0.0);
  for (int k : {1, 3}) {
    s.walls[k].motion = WallMotion::kMobile;
    s.walls[k].mass = 5.0;
    s.walls[k].damping = 50.0;
  }
  WorldDef def = testing::FrictionalDef(IntegratorType::kGear5, 2e-4);
  def.global_damping = 5.0;  // settle quickly
  World w(def, s.particles, s.walls);
  for (int step = 0; step < 50000; ++step) {
    w.SetAppliedForce(1, 20.0 * w.WallLength(1));
    w.SetAppliedForce(3, 20.0 * w.WallLength(3));
    w.Step();
  }
  // Translation at rest (rattlers may keep spinning: the drag acts on translation only).
  ASSERT_LT(w.Stored().kinetic_translational, 1e-8 * w.Stored().normal_elastic);
  const double width = w.WallLength(3), height = w.WallLength(1);
  // Nearly static (kinetic ~1e-9 of elastic energy; slow creep remains): the identities below
  // hold to the residual dynamic forces, measured ~1e-5 relative, hence the tolerance 1e-4.
  constexpr double kTol = 1e-4;
  EXPECT_NEAR(w.WallForce(1), 20.0 * height, kTol * w.WallForce(1));
  const Stress2 sigma = AverageStress(w, width * height, true);
  EXPECT_NEAR(sigma.xx, w.WallForce(1) / height, kTol * sigma.xx);
  EXPECT_NEAR(sigma.xx, w.WallForce(0) / height, kTol * sigma.xx);
  EXPECT_NEAR(sigma.yy, w.WallForce(3) / width, kTol * sigma.yy);
  EXPECT_NEAR(sigma.xy, sigma.yx, kTol * sigma.Pressure());  // torque balance
  EXPECT_GT(sigma.Pressure(), 0.0);                          // compression positive
  const ContactStatistics st = ComputeContactStatistics(w);
  EXPECT_GT(st.coordination, 2.0);
  EXPECT_LE(st.sliding_fraction, 1.0);
  EXPECT_GE(st.mean_mobilised, 0.0);
  EXPECT_LE(st.mean_mobilised, 1.0);
  for (const ContactInfo& c : w.Contacts()) {
    EXPECT_GT(c.overlap, 0.0);
    // Total = elastic + Eq. 8 dashpot; the dashpot part is small near rest (measured < 3e-4).
    EXPECT_LE(std::abs(c.elastic_normal_force - c.normal_force), 1e-3 * c.normal_force);
    if (!c.with_wall) {  // the contact point sits on both branch vectors
      const Vec2 pi{w.particles().x[c.i], w.particles().y[c.i]};
      const Vec2 pj{w.particles().x[c.j], w.particles().y[c.j]};
      EXPECT_NEAR(Length(pi + c.branch_i - (pj + c.branch_j)), 0.0, 1e-12);
    }
  }
}

TEST(Stability, EstimateUsesTheStiffestContact) {
  testing::PackingScene s = testing::MakeLatticePacking(16, 2, 0.0);
  s.walls = BoxWalls(0.05 * s.width, 0.95 * s.width, 0.05 * s.height, 0.95 * s.height);
  WorldDef def = testing::FrictionalDef(IntegratorType::kVelocityVerlet, 1e-4);
  World w(def, s.particles, s.walls);
  const StabilityEstimate e = EstimateStability(w);
  ASSERT_GT(e.max_stiffness, 0.0);
  EXPECT_GE(e.omega_network, e.omega_contact);
  EXPECT_NEAR(e.dt_limit, kVerletCriticalOmegaDt / e.omega_network, 1e-15);
  EXPECT_TRUE(e.stable);
  // The area law stiffens with overlap (k = k_n 2h / L_c ~ sqrt(delta)), Hooke does not.
  def.contact.normal_law = NormalLaw::kHooke;
  World hooke(def, s.particles, s.walls);
  EXPECT_EQ(EstimateStability(hooke).max_stiffness, def.contact.normal_stiffness);
  // t_s = sqrt(m / k_n).
  EXPECT_DOUBLE_EQ(CharacteristicTime(4.0, 1.0e4), 0.02);
}

}  // namespace
}  // namespace dem
