// tests/dem/collision_test.cc
// Two-body and frame checks: normal restitution of a damped linear contact against its closed
// form, momentum conservation in a free frictional collision, i<->j relabelling symmetry,
// frame independence (rotate the whole scene), and skin independence of the trajectory.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact_model.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

using testing::ExpectRelativeError;

// Head-on collision of two equal disks, Hooke + Eq. 8 normal damping, no friction.
double MeasuredRestitution(IntegratorType integrator, double steps_per_contact) {
  WorldDef def;
  def.integrator = integrator;
  def.contact.normal_law = NormalLaw::kHooke;
  def.contact.tangential_law = TangentialLaw::kNone;
  def.contact.normal_stiffness = 1.0e4;
  def.contact.normal_damping = 30.0;  // zeta = 30 / (2 sqrt(1e4 / m_eff)) ~ 0.09
  def.density = 1.0 / M_PI;           // m = 1 for R = 1
  def.skin = 0.1;
  const double m_eff = 0.5, v0 = 0.1;
  const double tc = LinearContactTime(1.0e4, 30.0, m_eff);
  def.time_step = tc / steps_per_contact;
  std::vector<ParticleDef> p(2);
  p[0].radius = p[1].radius = 1.0;
  p[0].position = {-1.0 - 0.25 * v0 * tc, 0.0};  // first touch a quarter t_c after start
  p[1].position = {1.0 + 0.25 * v0 * tc + 0.37 * def.time_step * v0, 0.0};  // onset mid-step
  p[0].velocity = {v0, 0.0};
  p[1].velocity = {-v0, 0.0};
  World w(def, p, {});
  w.Run(static_cast<std::int64_t>(3 * steps_per_contact));
  EXPECT_TRUE(w.Contacts().empty());
  return (w.particles().vx[1] - w.particles().vx[0]) / (2 * v0);
}

TEST(Restitution, DampedLinearContactMatchesClippedClosedForm) {
  const double expected = LinearRestitutionClipped(1.0e4, 30.0, 0.5);
  // The unclipped textbook value exp(-gamma t_c / 2) is visibly different: the test can tell.
  ASSERT_GT(std::abs(expected - LinearRestitution(1.0e4, 30.0, 0.5)), 1e-3);
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    const double e1 = MeasuredRestitution(it, 1600), e2 = MeasuredRestitution(it, 6400);
    // Analytic tolerance: the dashpot force jumps from 0 to m_eff gamma_n v_0 at first touch and
    // the clip ends the contact inside a step, so any fixed-step scheme is first order here
    // (measured: 6e-4, 1.5e-4, 3.8e-5, 1e-5 at 100 ... 6400 steps per contact). Hence 1e-4 at
    // 6400 steps per contact, and the error must fall by more than 2 for 4x smaller dt.
    ExpectRelativeError(expected, e2, 1e-4, std::string(ToString(it)) + " restitution");
    EXPECT_GT(std::abs(e1 - expected), 2.0 * std::abs(e2 - expected)) << ToString(it);
  }
}

// Oblique, spinning, frictional, damped pair, area law.
std::vector<ParticleDef> ObliquePair(double sign = 1.0) {
  std::vector<ParticleDef> p(2);
  p[0].radius = 0.5;
  p[1].radius = 0.35;
  p[0].position = {0.0, 0.0};
  p[1].position = {0.9, 0.3 * sign};
  p[0].velocity = {0.3, 0.05};
  p[1].velocity = {-0.4, -0.1};
  p[0].angular_velocity = 2.0;
  p[1].angular_velocity = -1.0;
  return p;
}

double AngularMomentum(const World& w) {
  const Particles& p = w.particles();
  double l = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    l += p.mass[k] * (p.x[k] * p.vy[k] - p.y[k] * p.vx[k]) +
         0.5 * p.mass[k] * p.radius[k] * p.radius[k] * p.omega[k];
  }
  return l;
}

TEST(FreeCollision, ConservesLinearAndAngularMomentum) {
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    WorldDef def = testing::FrictionalDef(it, 2e-4);
    World w(def, ObliquePair(), {});
    const Particles& p = w.particles();
    const double px0 = p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1];
    const double py0 = p.mass[0] * p.vy[0] + p.mass[1] * p.vy[1];
    const double l0 = AngularMomentum(w);
    bool touched = false;
    for (int s = 0; s < 5000; ++s) {
      w.Step();
      touched = touched || !w.Contacts().empty();
    }
    ASSERT_TRUE(touched);
    EXPECT_NEAR(p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1], px0, 1e-15);
    EXPECT_NEAR(p.mass[0] * p.vy[0] + p.mass[1] * p.vy[1], py0, 1e-15);
    // Angular momentum: exact torque balance (l_i + l_j = d) at each evaluation; the integrators
    // conserve it to their truncation error.
    EXPECT_NEAR(AngularMomentum(w), l0, 1e-7 * std::abs(l0)) << ToString(it);
    EXPECT_LT(w.ledger().friction, w.ledger().Dissipated());
    EXPECT_GT(w.ledger().friction, 0.0);
  }
}

TEST(Symmetry, RelabellingTheDisksGivesTheSameMotion) {
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    WorldDef def = testing::FrictionalDef(it, 2e-4);
    std::vector<ParticleDef> a = ObliquePair(), b = {a[1], a[0]};
    World wa(def, a, {}), wb(def, b, {});
    for (int s = 0; s < 1500; ++s) {
      wa.Step();
      wb.Step();
      if (s == 700) {  // mid-contact: negated n and t, so the same scalar xi and f_t
        const auto ca = wa.Contacts(), cb = wb.Contacts();
        ASSERT_EQ(ca.size(), 1u);
        ASSERT_EQ(cb.size(), 1u);
        EXPECT_NEAR(ca[0].normal.x, -cb[0].normal.x, 1e-14);
        EXPECT_NEAR(ca[0].normal_force, cb[0].normal_force, 1e-12 * ca[0].normal_force);
        EXPECT_NEAR(ca[0].tangential_force,
                    cb[0].tangential_force,
                    1e-10 * std::abs(ca[0].tangential_force));
        EXPECT_NEAR(ca[0].tangential_displacement,
                    cb[0].tangential_displacement,
                    1e-10 * std::abs(ca[0].tangential_displacement));
        EXPECT_NE(ca[0].tangential_force, 0.0);
      }
    }
    const Particles &pa = wa.particles(), &pb = wb.particles();
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(pa.vx[k], pb.vx[1 - k], 1e-12);
      EXPECT_NEAR(pa.vy[k], pb.vy[1 - k], 1e-12);
      EXPECT_NEAR(pa.omega[k], pb.omega[1 - k], 1e-12);
    }
  }
}

TEST(FrameIndependence, RotatingTheSceneRotatesEveryResult) {
  const double theta = 0.7;
  testing::PackingScene s = testing::MakeLatticePacking(25, 7, 0.5);
  // Pre-compress: walls moved in by 5 %.
  s.walls = BoxWalls(0.05 * s.width, 0.95 * s.width, 0.05 * s.height, 0.95 * s.height);
  testing::PackingScene r = s;
  for (ParticleDef& p : r.particles) {
    p.position = Rotate(p.position, theta);
    p.velocity = Rotate(p.velocity, theta);
  }
  for (WallDef& w : r.walls) w.normal = Rotate(w.normal, theta);  // s = x.n is invariant
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    WorldDef def = testing::FrictionalDef(it, 2e-4);
    World a(def, s.particles, s.walls), b(def, r.particles, r.walls);
    a.Run(3000);
    b.Run(3000);
    ASSERT_GE(a.Contacts().size(), 12u);
    for (std::size_t k = 0; k < s.particles.size(); ++k) {
      const Vec2 xa = Rotate({a.particles().x[k], a.particles().y[k]}, theta);
      const Vec2 va = Rotate({a.particles().vx[k], a.particles().vy[k]}, theta);
      EXPECT_NEAR(xa.x, b.particles().x[k], 1e-9);
      EXPECT_NEAR(xa.y, b.particles().y[k], 1e-9);
      EXPECT_NEAR(va.x, b.particles().vx[k], 1e-8);
      EXPECT_NEAR(va.y, b.particles().vy[k], 1e-8);
      EXPECT_NEAR(a.particles().omega[k], b.particles().omega[k], 1e-8);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(a.WallForce(k), b.WallForce(k), 1e-8 * (1 + std::abs(a.WallForce(k))));
    }
    EXPECT_NEAR(a.ledger().friction, b.ledger().friction, 1e-9 * a.ledger().friction);
  }
}

TEST(SkinIndependence, TwoSkinWidthsGiveTheSameTrajectoryBitForBit) {
  testing::PackingScene s = testing::MakeLatticePacking(25, 11, 0.5);
  s.walls = BoxWalls(0.02 * s.width, 0.98 * s.width, 0.02 * s.height, 0.98 * s.height);
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    WorldDef thin = testing::FrictionalDef(it, 2e-4), thick = thin;
    thin.skin = 0.02;
    thick.skin = 0.4;
    World a(thin, s.particles, s.walls), b(thick, s.particles, s.walls);
    a.Run(4000);
    b.Run(4000);
    EXPECT_GT(a.neighbor_rebuilds(), b.neighbor_rebuilds());  // the skins really differ
    EXPECT_GT(b.pair_candidates().size(), a.pair_candidates().size());
    EXPECT_EQ(a.particles().x, b.particles().x);
    EXPECT_EQ(a.particles().omega, b.particles().omega);
    EXPECT_EQ(a.StateHash(), b.StateHash());
  }
}

}  // namespace
}  // namespace dem
