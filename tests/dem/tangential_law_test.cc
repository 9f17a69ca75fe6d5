// tests/dem/tangential_law_test.cc
// The two tangential laws of dem/tangential_law.h, on one pair driven step by step through the
// pair kernel (disk i moved and turned by imposed step displacements, disk j fixed at the
// origin), so that every motion is exact and known:
//  * closed loops (squeeze, turn, release, turn back; squeeze, orbit, release, orbit back): the
//    Cundall-Strack spring keeps the closed-form remainder a (s_i(delta1) - s_i(delta0)) or
//    -(delta1 - delta0) N sin(beta / N), and the driver did exactly k_t xi^2 / 2 of work on a
//    loop that returns every body to its start; the path-independent spring returns to 0 and
//    the loop's work is 0 (no energy created below the slip limit);
//  * stick-slip closed form: slip at alpha k_t a_i phi = mu f_n, then the transmitted force holds
//    mu f_n exactly and the friction work is (mu f_n / alpha) a_i Delta phi;
//  * symmetry: action-reaction and zero total moment (angular momentum) with a loaded spring,
//    frame rotation of the whole pair, rigid rotation of the pair (objectivity);
//  * the World picks the law: default Cundall-Strack, same run same hash, the laws differ, the
//    contact records put the force where the kernel's torques say. (The energy ledger with the
//    path-independent law: tests/dem/energy_balance_test.cc.)
#include "dem/tangential_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dem/contact_geometry.h"
#include "dem/force_kernels.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

constexpr double kKn = 1.0e4, kKt = 1.0e3, kMu = 0.5;

// Disk i (slot 0) at angle psi from disk j (slot 1, at the origin), overlap delta0.
template <typename TLaw>
class DrivenPair {
 public:
  DrivenPair(double r_i, double r_j, double delta0, double psi = 0.0, double mu = kMu)
      : b_(r_i, r_j), mu_(mu), cl_(b_.PlacePair(delta0, psi)) {
    Evaluate();
  }

  // One step: disk i moves by (dx, dy) and turns by dphi, disk j turns by dphi_j. Returns the
  // work the driver does on the pair over the step (minus the contact's, trapezoid rule: exact
  // for the spring, whose force is linear in xi).
  double Move(double dx, double dy, double dphi, double dphi_j = 0.0) {
    return b_.Step(dx, dy, dphi, dphi_j, [this] { Evaluate(); });
  }
  // n steps of the same motion; returns the driver's work.
  double Repeat(int n, double dx, double dy, double dphi, double dphi_j = 0.0) {
    return b_.Repeat(n, dx, dy, dphi, dphi_j, [this] { Evaluate(); });
  }

  double xi() const { return cl_.xi[0]; }
  bool sliding() const { return cl_.sliding[0] != 0; }
  double friction() const { return friction_; }
  double normal_force() const { return cl_.normal_force[0]; }
  double tangential_force() const { return cl_.tangential_force[0]; }  // on i along t
  double fx(int k) const { return b_.fx[k]; }
  double fy(int k) const { return b_.fy[k]; }
  double torque(int k) const { return b_.torque[k]; }
  double x() const { return b_.x[0]; }
  double y() const { return b_.y[0]; }
  double Distance() const { return std::hypot(b_.x[0], b_.y[0]); }

 private:
  void Evaluate() {
    const internal::KernelInput in = b_.Input(kKn, kKt, mu_);
    internal::KernelOutput out;
    const internal::ScatterForces sink{in.fx, in.fy, in.torque};  // a serial step's sink
    internal::PairForces<HookeLaw, TLaw, true, false>(in, &cl_, 0, cl_.size(), sink, &out);
    friction_ += out.friction;
  }

  testing::DrivenBodies b_;
  double mu_;
  double friction_ = 0.0;
  ContactList cl_;
};

constexpr double kRi = 1.0, kRj = 0.6, kDelta0 = 1.0e-3, kDelta1 = 3.0e-3;
constexpr int kSteps = 400;

// The sagitta s_i of disk i at overlap delta (contact_geometry.h), l_i = R_i - s_i.
double SagittaI(double delta) { return ComputeSagittas(kRi, kRj, delta, kRi + kRj - delta).s_i; }

// Squeeze by delta1 - delta0, turn disk i by a, release, turn back: returns the driver's work.
template <typename TLaw>
double SqueezeTurnLoop(DrivenPair<TLaw>* p, double a) {
  const double squeeze = (kDelta1 - kDelta0) / kSteps;
  double w = p->Repeat(kSteps, -squeeze, 0.0, 0.0);
  w += p->Repeat(kSteps, 0.0, 0.0, a / kSteps);
  w += p->Repeat(kSteps, squeeze, 0.0, 0.0);
  w += p->Repeat(kSteps, 0.0, 0.0, -a / kSteps);
  return w;
}

TEST(ClosedLoop, SqueezeTurnReleaseTurnBackLeavesACundallStrackSpringButNoPathIndependentOne) {
  const double a = 2.0e-3;  // below the slip limit everywhere on the loop (checked)
  DrivenPair<CundallStrackLaw> cs(kRi, kRj, kDelta0);
  const double w_cs = SqueezeTurnLoop(&cs, a);
  EXPECT_FALSE(cs.sliding());
  EXPECT_EQ(cs.friction(), 0.0);
  // Turning at delta1 moves the contact point by -l_i(delta1) a, turning back at delta0 by
  // +l_i(delta0) a: xi = a (s_i(delta1) - s_i(delta0)), about 1.5e-6 m here.
  const double xi_cs = a * (SagittaI(kDelta1) - SagittaI(kDelta0));
  testing::ExpectRelativeError(xi_cs, cs.xi(), 1e-9, "Cundall-Strack remainder");
  EXPECT_GT(cs.xi(), 1e-6);
  // The loop returned every body to its start, yet the driver put k_t xi^2 / 2 into the spring.
  // (1e-4: the normal work of squeeze and release, 0.04 J each way, cancels to rounding.)
  testing::ExpectRelativeError(0.5 * kKt * xi_cs * xi_cs, w_cs, 1e-4, "work of the loop");

  DrivenPair<PathIndependentLaw> pi(kRi, kRj, kDelta0);
  const double w_pi = SqueezeTurnLoop(&pi, a);
  EXPECT_FALSE(pi.sliding());
  EXPECT_LT(std::abs(pi.xi()), 1e-15);  // rounding of the four sums (xi ~ R a = 2e-3 on the way)
  EXPECT_LT(std::abs(w_pi), 1e-9 * 0.5 * kKt * (kRi * a) * (kRi * a));
}

// Squeeze, orbit disk i about disk j by beta (no spin), release, orbit back.
template <typename TLaw>
double SqueezeOrbitLoop(DrivenPair<TLaw>* p, double beta) {
  const double squeeze = (kDelta1 - kDelta0) / kSteps;
  double w = p->Repeat(kSteps, -squeeze, 0.0, 0.0);
  for (int sign : {1, -1}) {
    const double d = p->Distance(), theta0 = std::atan2(p->y(), p->x());
    for (int k = 1; k <= kSteps; ++k) {
      const double th = theta0 + sign * beta * k / kSteps;
      w += p->Move(d * std::cos(th) - p->x(), d * std::sin(th) - p->y(), 0.0);
    }
    if (sign == 1) {  // release along the current normal
      const double th = theta0 + beta;
      w += p->Repeat(kSteps, squeeze * std::cos(th), squeeze * std::sin(th), 0.0);
    }
  }
  return w;
}

TEST(ClosedLoop, SqueezeOrbitReleaseOrbitBackLeavesACundallStrackSpringButNoPathIndependentOne) {
  const double beta = 2.0e-3;
  DrivenPair<CundallStrackLaw> cs(kRi, kRj, kDelta0);
  SqueezeOrbitLoop(&cs, beta);
  EXPECT_FALSE(cs.sliding());
  // Each orbit step moves the centre by the chord, d sin(h) along the new t: the spring keeps
  // (d1 - d0) N sin(beta / N) = -(delta1 - delta0) N sin(beta / N).
  const double xi_cs = -(kDelta1 - kDelta0) * kSteps * std::sin(beta / kSteps);
  testing::ExpectRelativeError(xi_cs, cs.xi(), 1e-6, "Cundall-Strack remainder");

  DrivenPair<PathIndependentLaw> pi(kRi, kRj, kDelta0);
  SqueezeOrbitLoop(&pi, beta);
  EXPECT_FALSE(pi.sliding());
  // alpha d sin(h) = (R_i + R_j) sin(h) at either distance: the two orbits cancel.
  EXPECT_LT(std::abs(pi.xi()), 1e-6 * std::abs(xi_cs));
}

// Spin disk i at overlap delta until well past the slip limit; closed forms of both laws.
template <typename TLaw>
void ExpectStickSlipClosedForm(const std::string& what) {
  const double delta = 2.0e-3, dphi = 1.0e-6;
  DrivenPair<TLaw> p(kRi, kRj, delta);
  const double d = kRi + kRj - delta, f_n = kKn * delta;
  const TangentialArms arm = TLaw::Pair(kRi, kRj, kRi - SagittaI(delta), 0.0, 1.0 / d);
  // xi = -a_i phi; the transmitted force alpha k_t |xi| reaches mu f_n at phi*.
  const double phi_star = kMu * f_n / (arm.alpha * kKt * arm.a_i);
  const int n_stick = static_cast<int>(std::floor(phi_star / dphi)) - 1;
  p.Repeat(n_stick, 0.0, 0.0, dphi);
  EXPECT_FALSE(p.sliding()) << what;
  testing::ExpectRelativeError(-arm.a_i * n_stick * dphi, p.xi(), 1e-9, what + ": stick xi");
  testing::ExpectRelativeError(arm.alpha * kKt * arm.a_i * n_stick * dphi,
                               p.tangential_force(),
                               1e-9,
                               what + ": stick force");
  EXPECT_EQ(p.friction(), 0.0) << what;
  // Slide on: the force on the centres holds mu f_n to rounding.
  p.Repeat(3, 0.0, 0.0, dphi);
  const double phi_slide_start = phi_star;
  const int n_more = 1000;
  p.Repeat(n_more, 0.0, 0.0, dphi);
  EXPECT_TRUE(p.sliding()) << what;
  EXPECT_NEAR(p.tangential_force(), kMu * f_n, 1e-13 * kMu * f_n) << what;
  EXPECT_NEAR(p.normal_force(), f_n, 1e-13 * f_n) << what;
  // Friction work: the cap of the spring force, mu f_n / alpha, times the slid arc a_i dphi.
  const double phi_end = (n_stick + 3 + n_more) * dphi;
  testing::ExpectRelativeError(kMu * f_n / arm.alpha * arm.a_i * (phi_end - phi_slide_start),
                               p.friction(),
                               1e-6,
                               what + ": friction work");
}

TEST(StickSlip, SpinningDiskSlipsWhereTheTransmittedForceReachesMuFn) {
  ExpectStickSlipClosedForm<CundallStrackLaw>("cundall-strack");
  ExpectStickSlipClosedForm<PathIndependentLaw>("path-independent");
}

// A loaded spring in a general position: forces opposite, and no net moment about the origin
// (linear and angular momentum conserved by the contact).
template <typename TLaw>
void ExpectActionReaction(const std::string& what) {
  DrivenPair<TLaw> p(kRi, kRj, kDelta1, 0.7);
  p.Repeat(50, 1e-6, -2e-6, 1.5e-5);
  ASSERT_GT(std::abs(p.xi()), 1e-5) << what;
  ASSERT_FALSE(p.sliding()) << what;
  const double f = std::hypot(p.fx(0), p.fy(0));
  EXPECT_EQ(p.fx(0), -p.fx(1)) << what;
  EXPECT_EQ(p.fy(0), -p.fy(1)) << what;
  // x_i x F_i + x_j x F_j + tau_i + tau_j, x_j = 0.
  const double moment = p.x() * p.fy(0) - p.y() * p.fx(0) + p.torque(0) + p.torque(1);
  EXPECT_LT(std::abs(moment), 1e-14 * f * (kRi + kRj)) << what;
  EXPECT_NE(p.torque(0), 0.0) << what;
}

TEST(Symmetry, ForcesAreOppositeAndTheContactExertsNoNetMoment) {
  ExpectActionReaction<CundallStrackLaw>("cundall-strack");
  ExpectActionReaction<PathIndependentLaw>("path-independent");
}

// The same motion in a frame rotated by psi: the same spring, the force rotated by psi.
template <typename TLaw>
void ExpectFrameIndependence(const std::string& what) {
  const double psi = 1.1, c = std::cos(psi), s = std::sin(psi);
  DrivenPair<TLaw> a(kRi, kRj, kDelta0), b(kRi, kRj, kDelta0, psi);
  for (int k = 0; k < 300; ++k) {
    const double dx = 1e-6 * std::sin(0.01 * k), dy = 3e-6 * std::cos(0.02 * k), dphi = 2e-6;
    a.Move(dx, dy, dphi);
    b.Move(c * dx - s * dy, s * dx + c * dy, dphi);
  }
  const double f = std::hypot(a.fx(0), a.fy(0));
  EXPECT_NEAR(a.xi(), b.xi(), 1e-9 * std::abs(a.xi())) << what;
  EXPECT_NEAR(c * a.fx(0) - s * a.fy(0), b.fx(0), 1e-9 * f) << what;
  EXPECT_NEAR(s * a.fx(0) + c * a.fy(0), b.fy(0), 1e-9 * f) << what;
  EXPECT_NEAR(a.torque(0), b.torque(0), 1e-9 * f * kRi) << what;
}

TEST(Symmetry, RotatingTheFrameRotatesTheForceAndKeepsTheSpring) {
  ExpectFrameIndependence<CundallStrackLaw>("cundall-strack");
  ExpectFrameIndependence<PathIndependentLaw>("path-independent");
}

// Objectivity: the pair turned rigidly by beta about j's centre (i orbits and both spin by the
// same angle) loads no spring, up to the chord-for-arc error of the steps, (R_i + R_j) beta h^2/6.
template <typename TLaw>
void ExpectRigidRotationLoadsNoSpring(const std::string& what) {
  const double beta = 0.5, h = beta / kSteps;
  DrivenPair<TLaw> p(kRi, kRj, kDelta1);
  const double d = p.Distance();
  for (int k = 1; k <= kSteps; ++k) {
    const double th = h * k;
    p.Move(d * std::cos(th) - p.x(), d * std::sin(th) - p.y(), h, h);
  }
  EXPECT_LT(std::abs(p.xi()), 1.01 * (kRi + kRj) * beta * h * h / 6.0) << what;
  EXPECT_GT(std::abs(p.xi()), 0.0) << what;  // the bound is the discretisation, not luck
}

TEST(Symmetry, TurningThePairRigidlyLoadsNoSpring) {
  ExpectRigidRotationLoadsNoSpring<CundallStrackLaw>("cundall-strack");
  ExpectRigidRotationLoadsNoSpring<PathIndependentLaw>("path-independent");
}

TEST(TangentialLaws, NamesRoundTripAndTheDefaultIsCundallStrack) {
  for (TangentialLaw l :
       {TangentialLaw::kNone, TangentialLaw::kCundallStrack, TangentialLaw::kPathIndependent}) {
    EXPECT_EQ(TangentialLawFromString(ToString(l)), l);
  }
  EXPECT_EQ(ToString(TangentialLaw::kPathIndependent), "path-independent");
  EXPECT_EQ(ContactModel{}.tangential_law, TangentialLaw::kCundallStrack);
  // A scene's material names the frictional laws only.
  ASSERT_EQ(kFrictionalTangentialLawNames.size(), 2u);
  EXPECT_EQ(kFrictionalTangentialLawNames[0].value, TangentialLaw::kCundallStrack);
  EXPECT_EQ(kFrictionalTangentialLawNames[1].value, TangentialLaw::kPathIndependent);
  ContactModel c;
  c.tangential_law = static_cast<TangentialLaw>(7);
  std::vector<std::string> diag;
  c.Validate(&diag);
  ASSERT_EQ(diag.size(), 1u);
  EXPECT_NE(diag[0].find("tangential_law"), std::string::npos);
  EXPECT_NE(diag[0].find("path-independent"), std::string::npos);
}

// A small frictional packing under two stress-controlled walls.
World CompressedPacking(TangentialLaw law, double dt, int steps) {
  testing::PackingScene s = testing::MakeLatticePacking(36, 3, 0.2);
  s.walls[1].motion = s.walls[3].motion = WallMotion::kMobile;
  s.walls[1].mass = s.walls[3].mass = 5.0;
  s.walls[1].damping = s.walls[3].damping = 50.0;
  WorldDef def = testing::FrictionalDef(IntegratorType::kGear5, dt);
  def.contact.tangential_law = law;
  def.contact.wall_friction_coefficient = 0.3;
  World w(def, s.particles, s.walls);
  for (int k = 0; k < steps; ++k) {
    w.SetAppliedForce(1, 20.0 * w.WallLength(1));
    w.SetAppliedForce(3, 20.0 * w.WallLength(3));
    w.Step();
  }
  return w;
}

TEST(TangentialLaws, TheWorldRunsTheChosenLawDeterministically) {
  const World cs = CompressedPacking(TangentialLaw::kCundallStrack, 4e-4, 2000);
  const World pi = CompressedPacking(TangentialLaw::kPathIndependent, 4e-4, 2000);
  const World pi2 = CompressedPacking(TangentialLaw::kPathIndependent, 4e-4, 2000);
  EXPECT_EQ(pi.StateHash(), pi2.StateHash());
  EXPECT_NE(pi.StateHash(), cs.StateHash());
  // The contact records follow the law: the force f_n n + f_t t at the reported point gives the
  // kernel's torque, whose arm is R_i for the path-independent law (tangential_law.h).
  int checked = 0;
  pi.ForEachContact([&](const ContactInfo& c) {
    if (c.with_wall || c.tangential_force == 0.0) return;
    const double r_i = pi.particles().radius[c.i], r_j = pi.particles().radius[c.j];
    const double d = Length(c.branch_j - c.branch_i);
    EXPECT_NEAR(Length(c.branch_i), r_i * d / (r_i + r_j), 1e-14 * r_i);
    ++checked;
  });
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace dem
