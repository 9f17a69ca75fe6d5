// tests/dem/friction_test.cc
// Coulomb friction closed forms with a single disk on a frictional floor wall (Eq. 9 plus the
// optional wall friction, Cundall-Strack spring, Eqs. 4-5) under gravity g:
//  * stick-slip: rotation locked, a slowly increasing push F; the disk sticks while F < mu m g,
//    slides with |f_t| = mu f_n exactly and accelerates at (F - mu m g)/m.
//  * slip-to-roll: launched at u0 without spin; ends rolling at 2 u0 / 3 (disk, I = m R^2/2;
//    STYLE 4b), with the angular momentum about the contact point conserved throughout; for
//    both tangential laws, whose lever arms on a wall differ (dem/tangential_law.h: the gap
//    R - delta for Cundall-Strack, the radius R for the path-independent law).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

constexpr double kR = 0.5, kM = 1.0, kG = 10.0, kKn = 1.0e5, kKt = 1.0e5;

WorldDef FloorDef(IntegratorType it, double mu, TangentialLaw law = TangentialLaw::kCundallStrack) {
  WorldDef def;
  def.contact.tangential_law = law;
  def.integrator = it;
  def.time_step = 1e-5;
  def.skin = 0.05;
  def.density = kM / (M_PI * kR * kR);
  def.gravity = {0, -kG};
  def.contact.normal_law = NormalLaw::kHooke;
  def.contact.normal_stiffness = kKn;
  def.contact.tangential_stiffness = kKt;
  def.contact.friction_coefficient = 0.0;  // no pairs here
  def.contact.wall_friction_coefficient = mu;
  return def;
}

std::vector<WallDef> Floor() {
  std::vector<WallDef> w(1);
  w[0].normal = {0, 1};
  w[0].position = 0;
  return w;
}

ParticleDef DiskAtRest(bool lock_rotation) {
  ParticleDef p;
  p.radius = kR;
  p.position = {0, kR - kM * kG / kKn};  // normal equilibrium: no normal oscillation
  p.fixed_rotation = lock_rotation;
  return p;
}

TEST(StickSlip, SlidesAtExactlyMuTimesTheNormalForce) {
  const double mu = 0.4;
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    WorldDef def = FloorDef(it, mu);
    def.time_step = 1e-4;  // omega_t dt = 0.03
    World w(def, {DiskAtRest(true)}, Floor());
    const double cap = mu * kM * kG;
    // F = rate t [N/s]. The undamped tangential spring, started by the ramp's kink at t = 0,
    // oscillates about the quasi-static force with amplitude rate / omega_t, omega_t =
    // sqrt(k_t / m) = 316 1/s: 3.2e-4 N here. That is the analytic tolerance below.
    const double rate = 0.1;
    // The push is held over each step, so add rate * dt for the staircase.
    const double lag = 1.01 * rate / std::sqrt(kKt / kM) + 2 * rate * def.time_step;
    bool slid = false;
    double f_at_slip = 0;
    for (int s = 0; s < 500000 && !slid; ++s) {
      w.SetExternalForce(0, {rate * w.time(), 0});
      w.Step();
      const auto c = w.Contacts();
      ASSERT_EQ(c.size(), 1u);
      if (c[0].sliding) {
        slid = true;
        EXPECT_NEAR(c[0].tangential_force, mu * c[0].normal_force, 1e-14 * cap);  // on the dot
        f_at_slip = rate * (w.time() - w.def().time_step);
      } else {
        // Stick: the spring balances the push. t = perp(n) = (-1, 0) for the floor, so the
        // force -F e_x is +F along t.
        ASSERT_NEAR(c[0].tangential_force, rate * w.time(), lag) << ToString(it);
      }
    }
    ASSERT_TRUE(slid) << ToString(it);
    // The push at first slip equals mu m g up to the spring's oscillation about quasi-statics.
    EXPECT_NEAR(f_at_slip, cap, lag) << ToString(it);
    // Keep pushing at 1.5 mu m g: sliding with |f_t| = mu f_n to rounding, a = (F - mu m g)/m.
    const double push = 1.5 * cap;
    w.SetExternalForce(0, {push, 0});
    w.Run(1000);
    const double v1 = w.particles().vx[0], t1 = w.time();
    for (int s = 0; s < 10000; ++s) {
      w.Step();
      const auto c = w.Contacts();
      ASSERT_TRUE(c[0].sliding);
      EXPECT_NEAR(std::abs(c[0].tangential_force), mu * c[0].normal_force, 1e-14 * cap);
    }
    const double accel = (w.particles().vx[0] - v1) / (w.time() - t1);
    testing::ExpectRelativeError((push - cap) / kM, accel, 1e-6, "sliding acceleration");
    EXPECT_GT(w.ledger().friction, 0.0);
  }
}

TEST(SlipToRoll, EndsRollingAtTwoThirdsOfTheLaunchSpeed) {
  const double mu = 0.3, u0 = 1.0;
  for (TangentialLaw law : {TangentialLaw::kCundallStrack, TangentialLaw::kPathIndependent}) {
    for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
      SCOPED_TRACE(std::string(ToString(law)) + "/" + std::string(ToString(it)));
      ParticleDef p = DiskAtRest(false);
      p.velocity = {u0, 0};
      World w(FloorDef(it, mu, law), {p}, Floor());
      const double inertia = 0.5 * kM * kR * kR;
      // The tangential force acts at depth y_f: on the wall plane (Cundall-Strack) or one radius
      // below the centre (path-independent), y_f = -delta.
      const bool radius_arm = law == TangentialLaw::kPathIndependent;
      const double y_f = radius_arm ? -kM * kG / kKn : 0.0;
      const auto contact_angular_momentum = [&] {  // about the point where f_t acts
        const Particles& q = w.particles();
        return -kM * (q.y[0] - y_f) * q.vx[0] + inertia * q.omega[0];
      };
      const double l0 = contact_angular_momentum();
      // Two finite-stiffness corrections to the rigid closed forms, both checked here:
      //  * the lever arm is the distance to the wall plane, R_e = R - delta, delta = m g / k_n
      //    (path-independent: R_e = R);
      //  * the spring first loads to the cap in t_load = mu m g / (k_t u0) (3 steps), which delays
      //    the full friction force by t_load / 2.
      const double r_e = radius_arm ? kR : kR - kM * kG / kKn, t_load = mu * kM * kG / (kKt * u0);
      // Sliding phase: v decreases at mu g, omega at -mu m g R_e / I, until v + omega R_e = 0.
      w.Run(5000);
      const double t_eff = w.time() - 0.5 * t_load;
      testing::ExpectRelativeError(u0 - mu * kG * t_eff, w.particles().vx[0], 1e-6, "sliding v");
      testing::ExpectRelativeError(
          -mu * kM * kG * r_e / inertia * t_eff, w.particles().omega[0], 1e-6, "sliding omega");
      EXPECT_TRUE(w.Contacts()[0].sliding);
      w.Run(20000);
      // Rolling. Angular momentum about the contact point is conserved, so
      //   v = u0 / (1 + I / (m R_e^2))  (= 2 u0 / 3 for R_e = R).
      // The released spring oscillates (no tangential damping on walls; period
      // 2 pi sqrt(m_t / k_t), m_t = 1 / (1/m + R_e^2 / I) ~ m / 3), and at the far end of each
      // swing it touches the cap again (undamped Cundall-Strack spring): average v over exactly ten
      // oscillation periods.
      const double m_t = 1.0 / (1.0 / kM + r_e * r_e / inertia);
      const int n = static_cast<int>(std::lround(10 * 2 * M_PI * std::sqrt(m_t / kKt) / 1e-5));
      double v_mean = 0, slip_max = 0;
      for (int s = 0; s < n; ++s) {
        w.Step();
        v_mean += w.particles().vx[0] / n;
        slip_max = std::max(slip_max, std::abs(w.particles().vx[0] + w.particles().omega[0] * r_e));
      }
      const double v_roll = u0 / (1.0 + inertia / (kM * r_e * r_e));
      EXPECT_NEAR(v_roll / (2.0 * u0 / 3.0), 1.0, 2e-4);  // the correction is small
      testing::ExpectRelativeError(v_roll, v_mean, 2e-5, "rolling speed");
      EXPECT_LT(slip_max, 0.05 * u0);
      testing::ExpectRelativeError(l0, contact_angular_momentum(), 1e-6, "L about contact");
    }
  }
}

}  // namespace
}  // namespace dem
