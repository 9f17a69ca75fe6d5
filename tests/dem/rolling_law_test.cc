// tests/dem/rolling_law_test.cc
// Rolling resistance (dem/rolling_law.h), verified like the tangential law
// (tangential_law_test.cc): one pair, or one disk on a wall, driven step by step through the
// kernels with imposed step rotations, so that every motion is exact and known:
//  * closed forms: below the limit the torque is k_r theta_r (k_r = k_t R_r^2); beyond it the
//    torque holds mu_r R_r f_n and the work dissipated is the limit torque times the plastic
//    rotation; unloading is elastic again; a contact that opens gives its spring energy to the
//    ledger; a disk rolling without slip on a wall (R_r = R) follows the same forms;
//  * symmetry: equal and opposite torques; a rigid rotation of the pair loads no rolling spring;
//    the mirror image gives the mirrored forces and opposite torques;
//  * the World: energy balance with rolling (tests/dem/energy_balance_test.cc runs the ledger
//    with it too), 1 and 2 threads bit-identical, the springs carried over neighbour rebuilds
//    (thin and thick skin give the same state), a checkpoint round trip bit-identical, a
//    checkpoint with rolling refused without it and the other way round, the ContactModel's
//    checks.
#include "dem/rolling_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "dem/force_kernels.h"
#include "dem/input_error.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

constexpr double kKn = 1.0e4, kKt = 1.0e3, kMu = 0.5, kMuR = 0.1;

// Disk i (slot 0) at angle psi from disk j (slot 1, at the origin), overlap delta; or (OnWall)
// one disk resting on the bottom wall (normal +y, plane y = 0) with overlap delta.
class Rig {
 public:
  Rig(double r_i, double r_j, double delta, double psi = 0.0)
      : b_(r_i, r_j), cl_(b_.PlacePair(delta, psi)) {
    cl_.rolling = {0.0};
    Evaluate();
  }
  static Rig OnWall(double r, double delta) {
    Rig rig(r, r, -1.0);  // the pair apart: the first evaluation loads nothing
    rig.walls_.resize(1);
    rig.walls_[0].normal = {0.0, 1.0};
    rig.walls_[0].s = 0.0;
    rig.b_.x = {0.0, 10.0};
    rig.b_.y = {r - delta, 10.0};
    rig.cl_.key[0] = PairKey(0, 0);
    rig.cl_.j[0] = 0;
    rig.Evaluate();
    return rig;
  }

  // One step: disk i moves by (dx, dy) and turns by dphi_i, disk j turns by dphi_j. Returns the
  // driver's work over the step (trapezoid rule: exact for the springs, linear in the motion).
  double Move(double dx, double dy, double dphi_i, double dphi_j = 0.0) {
    return b_.Step(dx, dy, dphi_i, dphi_j, [this] { Evaluate(); });
  }
  double Repeat(int n, double dx, double dy, double dphi_i, double dphi_j = 0.0) {
    return b_.Repeat(n, dx, dy, dphi_i, dphi_j, [this] { Evaluate(); });
  }

  // Branch lengths l_i, l_j to the chord midpoint (the Cundall-Strack arms) at the current state,
  // computed as the kernel does.
  double l_i() const { return b_.radius[0] - SagittaI(); }
  double l_j() const { return b_.radius[1] - (Overlap() - SagittaI()); }

  double theta() const { return cl_.rolling[0]; }
  double xi() const { return cl_.xi[0]; }
  double friction() const { return friction_; }
  double torque(int k) const { return b_.torque[k]; }
  double fx(int k) const { return b_.fx[k]; }
  double fy(int k) const { return b_.fy[k]; }
  double tangential_force() const { return cl_.tangential_force[0]; }

  bool rolling = true;  // false: the kernels without rolling resistance, same rig

 private:
  double Distance() const { return std::sqrt(b_.x[0] * b_.x[0] + b_.y[0] * b_.y[0]); }
  double Overlap() const { return b_.radius[0] + b_.radius[1] - Distance(); }
  double SagittaI() const {
    return Overlap() * (2.0 * b_.radius[1] - Overlap()) * 0.5 * (1.0 / Distance());
  }
  template <bool kRolling>
  void Kernels(const internal::KernelInput& in, internal::KernelOutput* out) {
    const internal::ScatterForces sink{in.fx, in.fy, in.torque};
    if (!walls_.empty()) {
      internal::WallForces<CundallStrackLaw, true, false, kRolling>(
          in, &walls_, &cl_, 0, cl_.size(), sink, out);
    } else {
      internal::PairForces<HookeLaw, CundallStrackLaw, true, false, kRolling>(
          in, &cl_, 0, cl_.size(), sink, out);
    }
  }
  void Evaluate() {
    internal::KernelInput in = b_.Input(kKn, kKt, kMu);
    in.mu_wall = kMu;
    in.mu_r = kMuR;
    internal::KernelOutput out;
    if (rolling) {
      Kernels<true>(in, &out);
    } else {
      Kernels<false>(in, &out);
    }
    friction_ += out.friction;
  }

  testing::DrivenBodies b_;
  std::vector<Wall> walls_;
  double friction_ = 0.0;
  ContactList cl_;
};

constexpr double kRi = 1.0, kRj = 0.6, kDelta = 1.0e-3;
const double kRr = RollingResistance::Radius(kRi, kRj);           // 0.375
const double kKr = RollingResistance::Stiffness(kKt, kRr);        // k_t R_r^2
const double kLimit = RollingResistance::Limit(kMuR, kRr, kKn * kDelta);  // mu_r R_r f_n (Hooke)

// Turns the pair against each other by `total` in n steps without moving the tangential spring:
// d phi_i = l_j s, d phi_j = -l_i s, so l_i d phi_i + l_j d phi_j = 0 and d theta_r = d s.
double Roll(Rig* rig, double total, int n) {
  const double d = rig->l_i() + rig->l_j(), s = total / (d * n);
  return rig->Repeat(n, 0.0, 0.0, rig->l_j() * s, -rig->l_i() * s);
}

TEST(RollingLaw, BelowTheLimitTheTorqueIsKrThetaEqualAndOppositeAndStoresItsWork) {
  EXPECT_DOUBLE_EQ(kRr, kRi * kRj / (kRi + kRj));
  Rig rig(kRi, kRj, kDelta);
  const double theta = 0.5 * kLimit / kKr;
  const double work = Roll(&rig, theta, 200);
  testing::ExpectRelativeError(theta, rig.theta(), 1e-12, "theta_r");
  testing::ExpectRelativeError(-kKr * theta, rig.torque(0), 1e-9, "torque on i");
  // Equal and opposite: the tangential spring is not loaded (to the rounding of l_i l_j s).
  EXPECT_NEAR(rig.torque(1), -rig.torque(0), 1e-12 * kLimit);
  EXPECT_LT(std::abs(rig.xi()), 1e-16);
  EXPECT_LT(std::abs(rig.fy(0)), 1e-12);  // the force stays normal (along x here)
  EXPECT_EQ(rig.friction(), 0.0);
  // The driver's work is the spring's energy k_r theta^2 / 2.
  testing::ExpectRelativeError(RollingResistance::Energy(kKr, theta), work, 1e-9, "stored work");
}

TEST(RollingLaw, BeyondTheLimitTheTorqueHoldsMuRRrFnAndThePlasticWorkIsDissipated) {
  Rig rig(kRi, kRj, kDelta);
  const double theta_c = kLimit / kKr, total = 3.0 * theta_c;
  const int n = 3000;
  const double work = Roll(&rig, total, n);
  testing::ExpectRelativeError(-kLimit, rig.torque(0), 1e-12, "limit torque on i");
  EXPECT_NEAR(rig.torque(1), -rig.torque(0), 1e-12 * kLimit);
  testing::ExpectRelativeError(theta_c, rig.theta(), 1e-12, "spring at the limit");
  // Dissipated: the limit torque times the plastic rotation (total - theta_c), to within the
  // step that crosses the limit (its trapezoid straddles it).
  const double step = total / n;
  EXPECT_NEAR(kLimit * (total - theta_c), rig.friction(), kLimit * step);
  // The ledger closes to rounding: work = stored + dissipated.
  testing::ExpectRelativeError(work, RollingResistance::Energy(kKr, rig.theta()) + rig.friction(),
                               1e-9, "work = stored + dissipated");
  // Turning back is elastic at once: after -0.5 theta_c the torque is -limit + k_r 0.5 theta_c.
  const double dissipated = rig.friction();
  Roll(&rig, -0.5 * theta_c, 500);
  testing::ExpectRelativeError(-0.5 * kLimit, rig.torque(0), 1e-9, "elastic unloading");
  EXPECT_EQ(rig.friction(), dissipated);
  // And at -theta_c past zero the limit holds the other way.
  Roll(&rig, -3.0 * theta_c, 3000);
  testing::ExpectRelativeError(kLimit, rig.torque(0), 1e-12, "reverse limit");
}

TEST(RollingLaw, AnOpeningContactResetsTheSpringAndDissipatesItsEnergy) {
  Rig rig(kRi, kRj, kDelta);
  const double theta = 0.5 * kLimit / kKr;
  Roll(&rig, theta, 100);
  rig.Move(2.0 * kDelta, 0.0, 0.0);  // apart along the normal (x)
  EXPECT_EQ(rig.theta(), 0.0);
  EXPECT_EQ(rig.torque(0), 0.0);
  testing::ExpectRelativeError(RollingResistance::Energy(kKr, theta), rig.friction(), 1e-9,
                               "spring energy counted as dissipation");
}

TEST(RollingLaw, ARigidRotationOfThePairLoadsNoRollingSpring) {
  // Both disks turn by the same angle while i orbits j: the kernel's torques are exactly those
  // of the kernel without rolling resistance.
  Rig with(kRi, kRj, kDelta), without(kRi, kRj, kDelta);
  without.rolling = false;
  const double beta = 1e-5, d = kRi + kRj - kDelta;
  for (int k = 1; k <= 100; ++k) {
    const double dx = d * (std::cos(k * beta) - std::cos((k - 1) * beta));
    const double dy = d * (std::sin(k * beta) - std::sin((k - 1) * beta));
    with.Move(dx, dy, beta, beta);
    without.Move(dx, dy, beta, beta);
  }
  EXPECT_EQ(with.theta(), 0.0);
  EXPECT_EQ(with.torque(0), without.torque(0));
  EXPECT_EQ(with.torque(1), without.torque(1));
  EXPECT_EQ(with.fx(0), without.fx(0));
  EXPECT_EQ(with.friction(), without.friction());
}

TEST(RollingLaw, TheMirrorImageGivesMirroredForcesAndOppositeTorques) {
  // Pair at psi with rotations (a, b), and its mirror in the y axis: psi' = pi - psi with
  // rotations (-a, -b). Loaded past the rolling limit and with a tangential spring.
  const double psi = 0.3;
  Rig a(kRi, kRj, kDelta, psi), m(kRi, kRj, kDelta, M_PI - psi);
  for (int k = 0; k < 1500; ++k) {
    a.Move(0.0, 0.0, 2e-6, -1e-6);
    m.Move(0.0, 0.0, -2e-6, 1e-6);
  }
  ASSERT_GT(a.friction(), 0.0);  // the rolling limit was reached
  const double tol = 1e-9 * kLimit;
  EXPECT_NEAR(a.torque(0), -m.torque(0), tol);
  EXPECT_NEAR(a.torque(1), -m.torque(1), tol);
  EXPECT_NEAR(a.fx(0), -m.fx(0), 1e-9 * kKn * kDelta);
  EXPECT_NEAR(a.fy(0), m.fy(0), 1e-9 * kKn * kDelta);
  EXPECT_NEAR(a.friction(), m.friction(), 1e-9 * a.friction());
  // Angular momentum: the torques and the moment of the pair of forces add up to zero.
  const double d = kRi + kRj - kDelta;
  const double moment = d * (std::cos(psi) * a.fy(0) - std::sin(psi) * a.fx(0));  // r_ij x f_i
  EXPECT_NEAR(a.torque(0) + a.torque(1) + moment, 0.0, tol);
}

TEST(RollingLaw, ADiskRollingWithoutSlipOnAWallFollowsTheSameClosedForms) {
  // The disk turns by dphi and moves by -gap dphi along x: the contact point does not slip
  // (du = -dx - gap dphi = 0 with t = (-1, 0)), theta_r = phi, R_r = R, k_r = k_t R^2.
  const double r = 0.8, delta = 2e-3;
  Rig rig = Rig::OnWall(r, delta);
  const double k_r = RollingResistance::Stiffness(kKt, r);
  const double limit = RollingResistance::Limit(kMuR, r, kKn * delta);
  const double theta_c = limit / k_r, gap = r - delta;
  const int n = 2000;
  const double dphi = 0.5 * theta_c / (n / 4);
  const double work_elastic = rig.Repeat(n / 4, -gap * dphi, 0.0, dphi);
  testing::ExpectRelativeError(0.5 * theta_c, rig.theta(), 1e-12, "theta_r on the wall");
  testing::ExpectRelativeError(-k_r * rig.theta(), rig.torque(0), 1e-9, "elastic torque");
  EXPECT_LT(std::abs(rig.xi()), 1e-18);  // no slip: the tangential spring is idle
  EXPECT_EQ(rig.tangential_force(), 0.0);
  const double work = rig.Repeat(3 * n / 4, -gap * dphi, 0.0, dphi);
  testing::ExpectRelativeError(-limit, rig.torque(0), 1e-12, "limit torque on the wall");
  const double total = n * dphi;
  EXPECT_NEAR(limit * (total - theta_c), rig.friction(), limit * dphi);
  testing::ExpectRelativeError(work_elastic + work,
                               RollingResistance::Energy(k_r, rig.theta()) + rig.friction(), 1e-9,
                               "work = stored + dissipated on the wall");
}

// --- The World ---

using Scene = testing::MovingWallScene;

// The determinism tests' scene (rolling also at its frictional walls) with rolling coefficient mu_r.
Scene RollingScene(int n, double mu_r) {
  Scene sc = testing::MakeMovingWallScene(IntegratorType::kGear5, n, 11, 1.15);
  sc.def.contact.rolling_friction = mu_r;
  return sc;
}

void Drive(World* w, int steps) { testing::DriveAtStress(w, steps); }

TEST(RollingWorld, RollingChangesTheRunAndClosesTheLedger) {
  const Scene with = RollingScene(100, 0.2), without = RollingScene(100, 0.0);
  World a(with.def, with.s.particles, with.s.walls), b(without.def, without.s.particles,
                                                      without.s.walls);
  const double e0 = a.Stored().Total();
  Drive(&a, 3000);
  Drive(&b, 3000);
  EXPECT_NE(a.StateHash(), b.StateHash());
  EXPECT_GT(a.Stored().rolling_elastic, 0.0);
  EXPECT_EQ(b.Stored().rolling_elastic, 0.0);
  EXPECT_TRUE(b.pair_candidates().rolling.empty());  // not stored without it
  const double work = a.ledger().boundary_work;
  const double residual = work - (a.Stored().Total() - e0) - a.ledger().Dissipated();
  EXPECT_GT(work, 0.0);
  EXPECT_LT(std::abs(residual), 1e-3 * std::abs(work)) << "W = " << work;
}

TEST(RollingWorld, OneAndTwoThreadsAreBitIdentical) {
  Scene sc = RollingScene(100, 0.2);
  std::uint64_t hash[2];
  for (int t : {1, 2}) {
    sc.def.threads = t;
    World w(sc.def, sc.s.particles, sc.s.walls);
    Drive(&w, 1000);
    ASSERT_GT(w.neighbor_rebuilds(), 1);
    hash[t - 1] = w.StateHash();
  }
  EXPECT_EQ(hash[0], hash[1]);
}

TEST(RollingWorld, TheSpringsSurviveNeighbourRebuilds) {
  // A thin skin rebuilds the lists often, a thick one hardly: the same run only if every
  // rebuild carries the rolling springs over (the state hash does not depend on the skin).
  Scene thin = RollingScene(100, 0.2), thick = RollingScene(100, 0.2);
  thin.def.skin = 0.02;
  thick.def.skin = 0.5;
  World a(thin.def, thin.s.particles, thin.s.walls), b(thick.def, thick.s.particles,
                                                      thick.s.walls);
  Drive(&a, 2000);
  Drive(&b, 2000);
  ASSERT_GT(a.neighbor_rebuilds(), b.neighbor_rebuilds() + 5);
  EXPECT_GT(a.Stored().rolling_elastic, 0.0);
  EXPECT_EQ(a.StateHash(), b.StateHash());
}

TEST(RollingWorld, CheckpointRoundTripIsBitIdenticalAndAnotherRollingSettingIsRefused) {
  const Scene sc = RollingScene(60, 0.2);
  World straight(sc.def, sc.s.particles, sc.s.walls);
  Drive(&straight, 1500);
  std::stringstream checkpoint;
  straight.Save(checkpoint);
  const std::string bytes = checkpoint.str();
  const std::int64_t rebuilds = straight.neighbor_rebuilds();
  Drive(&straight, 2500);
  ASSERT_GT(straight.neighbor_rebuilds(), rebuilds);  // the springs are carried over a rebuild
  World resumed(sc.def, sc.s.particles, sc.s.walls);
  resumed.Restore(checkpoint);
  Drive(&resumed, 2500);
  EXPECT_EQ(resumed.StateHash(), straight.StateHash());
  EXPECT_EQ(resumed.pair_candidates().rolling, straight.pair_candidates().rolling);
  EXPECT_EQ(resumed.particles().omega, straight.particles().omega);
  // A world without rolling resistance refuses it (and so does the other way round).
  const Scene plain = RollingScene(60, 0.0);
  World other(plain.def, plain.s.particles, plain.s.walls);
  std::stringstream in(bytes);
  EXPECT_THROW(other.Restore(in), InputError);
  std::stringstream plain_checkpoint;
  other.Save(plain_checkpoint);
  World rolling(sc.def, sc.s.particles, sc.s.walls);
  EXPECT_THROW(rolling.Restore(plain_checkpoint), InputError);
}

TEST(RollingWorld, TheContactModelRefusesANegativeOrFrictionlessRollingCoefficient) {
  ContactModel c;
  c.rolling_friction = -0.1;
  std::vector<std::string> d;
  c.Validate(&d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("rolling_friction"), std::string::npos);
  c.rolling_friction = 0.1;
  c.friction_coefficient = 0.0;
  d.clear();
  c.Validate(&d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("unless friction is on"), std::string::npos);
  EXPECT_FALSE(c.HasRolling());
  c.friction_coefficient = 0.5;
  EXPECT_TRUE(c.HasRolling());
  EXPECT_FALSE(c.HasWallRolling());  // the walls are frictionless by default
}

}  // namespace
}  // namespace dem
