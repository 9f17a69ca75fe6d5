// tests/dem/energy_balance_test.cc
// Energy accounting (energy.h) on a small packing compressed by two stress-controlled walls
// (mobile, F_applied = P x current wall length, set every step), with friction, Eq. 8 and Eq. 9
// damping, wall dashpots and global drag all on, for every normal law and both tangential laws
// (dem/tangential_law.h), and with rolling resistance (dem/rolling_law.h):
//   boundary work = (stored(t) - stored(0)) + dissipated
// holds to the integrators' accuracy, and the residual shrinks with dt.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

struct Balance {
  double boundary_work, stored_change, dissipated, friction, residual;
  double rolling_elastic = 0.0;  // k_r theta_r^2 / 2 at the end
};

// rolling: mu_r of the rolling resistance (dem/rolling_law.h), with wall friction so that the
// walls' rolling springs are in the ledger too; 0: neither.
Balance Compress(IntegratorType it, double dt, double duration, NormalLaw law,
                 TangentialLaw tangential, double rolling = 0.0) {
  testing::PackingScene s = testing::MakeLatticePacking(36, 3, 0.2);
  s.walls[1].motion = s.walls[3].motion = WallMotion::kMobile;  // right and top
  s.walls[1].mass = s.walls[3].mass = 5.0;
  s.walls[1].damping = s.walls[3].damping = 50.0;
  WorldDef def = testing::FrictionalDef(it, dt);
  def.contact.normal_law = law;
  def.contact.tangential_law = tangential;
  def.global_damping = 0.5;
  if (rolling > 0) {
    def.contact.rolling_friction = rolling;
    def.contact.wall_friction_coefficient = 0.3;
  }
  World w(def, s.particles, s.walls);
  const double e0 = w.Stored().Total();
  const double pressure = 20.0;  // [N/m], P / k_n = 2e-3
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    w.SetAppliedForce(1, pressure * w.WallLength(1));
    w.SetAppliedForce(3, pressure * w.WallLength(3));
    w.Step();
  }
  Balance b;
  b.boundary_work = w.ledger().boundary_work;
  b.stored_change = w.Stored().Total() - e0;
  b.dissipated = w.ledger().Dissipated();
  b.friction = w.ledger().friction;
  b.residual = b.boundary_work - b.stored_change - b.dissipated;
  b.rolling_elastic = w.Stored().rolling_elastic;
  return b;
}

TEST(EnergyBalance, BoundaryWorkEqualsStoredChangePlusDissipation) {
  for (const auto& [law, tangential, rolling] :
       {std::tuple{NormalLaw::kOverlapArea, TangentialLaw::kCundallStrack, 0.0},
        std::tuple{NormalLaw::kHooke, TangentialLaw::kCundallStrack, 0.0},
        std::tuple{NormalLaw::kOverlapArea, TangentialLaw::kPathIndependent, 0.0},
        std::tuple{NormalLaw::kOverlapArea, TangentialLaw::kCundallStrack, 0.2}}) {
    for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
      const Balance coarse = Compress(it, 4e-4, 1.0, law, tangential, rolling);
      const Balance fine = Compress(it, 2e-4, 1.0, law, tangential, rolling);
      const std::string what = std::string(ToString(it)) + "/" + std::string(ToString(law)) + "/" +
                               std::string(ToString(tangential)) +
                               (rolling > 0 ? "/rolling" : "");
      // With rolling resistance its springs are loaded at the end (they are in the ledger).
      EXPECT_EQ(fine.rolling_elastic > 0.0, rolling > 0) << what;
      // All channels are active, so a missing or double-counted term would show.
      EXPECT_GT(fine.boundary_work, 0.0) << what;
      EXPECT_GT(fine.friction, 0.01 * fine.dissipated) << what;
      EXPECT_GT(fine.stored_change, 0.01 * fine.boundary_work) << what;
      // Residual far inside the 1 % the virtual lab needs per cycle (measured 3e-5 ... 1.3e-4).
      EXPECT_LT(std::abs(fine.residual), 2e-4 * fine.boundary_work)
          << what << ": W = " << fine.boundary_work << ", dE = " << fine.stored_change
          << ", D = " << fine.dissipated;
      // Convergence: the ledger itself is second order (trapezoidal powers), but the trajectory
      // crosses non-smooth events (contact onset with the Eq. 8 dashpot jump, Coulomb cap
      // switching, Hooke's kink at delta = 0), and halving dt changes a chaotic trajectory; the
      // measured residual ratios for dt -> dt/2 are 2.2 ... 3.8. Require a clear decrease.
      EXPECT_GT(std::abs(coarse.residual), 1.8 * std::abs(fine.residual))
          << what << ": residuals " << coarse.residual << " -> " << fine.residual;
    }
  }
}

}  // namespace
}  // namespace dem
