// tests/dem/contact_law_test.cc
// Pure parts of the contact model: the normal laws of contact_law.h (closed forms, and for every
// registered law U' = f, f' = k and the dispatch), the Cundall-Strack cap (Eqs. 4-5), history
// carry-over across rebuilds, the enum string round trips and the linear spring-dashpot closed
// forms.
#include "dem/contact_law.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact_list.h"
#include "dem/contact_model.h"
#include "dem/integrator.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

TEST(CundallStrack, SticksBelowTheCapAndHoldsExactlyMuFnWhenSliding) {
  const double k_t = 100.0, cap = 0.5 * 10.0;  // mu f_n = 5
  double xi = 0.0, friction = 0.0;
  std::uint8_t sliding = 9;
  EXPECT_DOUBLE_EQ(CundallStrack(0.01, cap, k_t, &xi, &friction, &sliding), -1.0);
  EXPECT_EQ(sliding, 0);
  EXPECT_EQ(friction, 0.0);
  EXPECT_DOUBLE_EQ(xi, 0.01);
  // Push past the cap: |f_t| = mu f_n exactly, spring holds the cap.
  const double f = CundallStrack(0.1, cap, k_t, &xi, &friction, &sliding);
  EXPECT_EQ(f, -cap);
  EXPECT_EQ(sliding, 1);
  EXPECT_DOUBLE_EQ(xi, cap / k_t);
  // Sliding work: k_t (xi_old + xi_new)/2 (xi_trial - xi_new) = 100 * 0.03 * 0.06.
  EXPECT_NEAR(friction, 100.0 * 0.5 * (0.01 + 0.05) * (0.11 - 0.05), 1e-14);
  // Reverse: unloads elastically first.
  EXPECT_DOUBLE_EQ(CundallStrack(-0.02, cap, k_t, &xi, &friction, &sliding), -3.0);
  EXPECT_EQ(sliding, 0);
  // Negative side caps symmetrically.
  EXPECT_EQ(CundallStrack(-1.0, cap, k_t, &xi, &friction, &sliding), cap);
}

TEST(CarryOverHistory, KeepsMatchedKeysAndZeroesNewOnes) {
  const std::vector<std::uint64_t> old_keys = {
      PairKey(0, 1), PairKey(0, 5), PairKey(2, 3), PairKey(7, 9)};
  const std::vector<double> old_xi = {1.0, 2.0, 3.0, 4.0};
  const std::vector<std::uint64_t> new_keys = {
      PairKey(0, 5), PairKey(1, 2), PairKey(2, 3), PairKey(8, 9)};
  std::vector<double> xi;
  CarryOverHistory(old_keys, old_xi, new_keys, &xi);
  EXPECT_EQ(xi, (std::vector<double>{2.0, 0.0, 3.0, 0.0}));
}

TEST(Enums, RoundTripThroughStrings) {
  for (NormalLaw l : {NormalLaw::kHooke, NormalLaw::kOverlapArea}) {
    EXPECT_EQ(NormalLawFromString(ToString(l)), l);
  }
  for (TangentialLaw l : {TangentialLaw::kNone, TangentialLaw::kCundallStrack}) {
    EXPECT_EQ(TangentialLawFromString(ToString(l)), l);
  }
  for (IntegratorType t : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    EXPECT_EQ(IntegratorTypeFromString(ToString(t)), t);
  }
  EXPECT_FALSE(NormalLawFromString("hertz").has_value());
}

TEST(LinearContact, CollisionParametersInvertTheClosedForms) {
  const double m = 0.7, tc = 0.013, e = 0.6;
  const SpringDashpot sd = LinearContactFromCollision(tc, e, m);
  EXPECT_NEAR(LinearContactTime(sd.stiffness, sd.damping, m), tc, 1e-15);
  EXPECT_NEAR(LinearRestitution(sd.stiffness, sd.damping, m), e, 1e-14);
  // The no-tension clip makes the disks leave earlier and faster: e_clipped > e.
  EXPECT_GT(LinearRestitutionClipped(sd.stiffness, sd.damping, m), e);
  EXPECT_EQ(LinearRestitutionClipped(1.0, 0.0, 1.0), 1.0);
}

TEST(ContactModel, ValidateNamesFieldValueAndConstraint) {
  ContactModel c;
  c.normal_stiffness = -1;
  c.friction_coefficient = -0.3;
  std::vector<std::string> d;
  c.Validate(&d);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "ContactModel::normal_stiffness = -1, violated constraint: > 0");
  EXPECT_EQ(d[1], "ContactModel::friction_coefficient = -0.3, violated constraint: >= 0");
}

// --- Normal laws (contact_law.h)

TEST(HookeLaw, ClosedForms) {
  const double k = 3.0e5, delta = 2.0e-3;
  const PairOverlap o = MakePairOverlap(1.0, 0.6, delta, 1.6 - delta);
  EXPECT_EQ(HookeLaw::Force(k, o), k * delta);
  EXPECT_EQ(HookeLaw::Energy(k, o), 0.5 * k * delta * delta);
  EXPECT_EQ(HookeLaw::Stiffness(k, o), k);
  // Eq. 9: the disk-wall law is the same linear spring.
  EXPECT_EQ(LinearSpring::Force(k, delta), HookeLaw::Force(k, o));
}

TEST(OverlapAreaLaw, IsEq3WithTheLensArea) {
  const double k = 2.0e6, r_i = 1.0e-3, r_j = 0.7e-3;
  for (double ratio : {1e-6, 1e-4, 1e-2, 0.2}) {
    const double delta = ratio * r_j;
    const PairOverlap o = MakePairOverlap(r_i, r_j, delta, r_i + r_j - delta);
    testing::ExpectRelativeError(k * LensArea(r_i, r_j, delta) / (r_i + r_j),
                                 OverlapAreaLaw::Force(k, o),
                                 1e-14,
                                 "f = k_n A / L_c");
  }
}

TEST(OverlapAreaLaw, StiffnessOfEqualDisksIsTheChordOverLc) {
  // Equal radii R: s_i = s_j = delta / 2, h = sqrt(s (2R - s)), k_tan = k_n 2h / 2R.
  const double k = 1.0e6, r = 0.5, delta = 1e-3;
  const PairOverlap o = MakePairOverlap(r, r, delta, 2 * r - delta);
  const double s = 0.5 * delta, h = std::sqrt(s * (2 * r - s));
  testing::ExpectRelativeError(
      k * 2 * h / (2 * r), OverlapAreaLaw::Stiffness(k, o), 1e-14, "k_tan");
  EXPECT_LT(OverlapAreaLaw::Stiffness(k, o), k);  // BiaxialDef::DtLimit relies on k_tan < k_n
}

// The invariants every registered law must satisfy: U' = f (Energy is the potential of Force),
// f' = k (Stiffness is the tangent of Force), U(0) = f(0) = 0, f > 0 in contact.
TEST(NormalLaws, EnergyForceAndStiffnessAreConsistentForEveryLaw) {
  const double k = 1.0e6, r_i = 1.0, r_j = 0.8;
  int laws = 0;
  ForEachNormalLaw([&](auto law) {
    using Law = decltype(law);
    ++laws;
    const std::string name(Law::kName);
    const auto at = [&](double delta) {
      return MakePairOverlap(r_i, r_j, delta, r_i + r_j - delta);
    };
    for (double delta : {1e-4, 1e-3, 1e-2, 0.1}) {
      const double h = 1e-4 * delta;
      const double dU = (Law::Energy(k, at(delta + h)) - Law::Energy(k, at(delta - h))) / (2 * h);
      const double df = (Law::Force(k, at(delta + h)) - Law::Force(k, at(delta - h))) / (2 * h);
      // Central differences: O(h^2) truncation plus rounding ~ 1e-16 U / h.
      testing::ExpectRelativeError(Law::Force(k, at(delta)), dU, 1e-7, name + " U'(delta)");
      testing::ExpectRelativeError(Law::Stiffness(k, at(delta)), df, 1e-6, name + " f'(delta)");
      EXPECT_GT(Law::Force(k, at(delta)), 0.0) << name;
    }
    EXPECT_EQ(Law::Energy(k, at(0.0)), 0.0) << name;
    EXPECT_EQ(Law::Force(k, at(0.0)), 0.0) << name;
    // The run-time forms dispatch to the same functions.
    EXPECT_EQ(ElasticForce(Law::kKind, k, at(1e-3)), Law::Force(k, at(1e-3))) << name;
    EXPECT_EQ(ElasticEnergy(Law::kKind, k, at(1e-3)), Law::Energy(k, at(1e-3))) << name;
    EXPECT_EQ(TangentStiffness(Law::kKind, k, at(1e-3)), Law::Stiffness(k, at(1e-3))) << name;
  });
  EXPECT_EQ(laws, 2);
}

TEST(NormalLaws, DispatchPicksTheRegisteredStructAndNamesAreUnique) {
  ForEachNormalLaw([&](auto law) {
    using Law = decltype(law);
    EXPECT_EQ(WithNormalLaw(Law::kKind, [](auto l) { return decltype(l)::kKind; }), Law::kKind);
    EXPECT_EQ(NormalLawFromString(Law::kName), Law::kKind);
    EXPECT_EQ(ToString(Law::kKind), Law::kName);
  });
  EXPECT_EQ(NormalLawNames(), (std::vector<std::string>{"area", "hooke"}));
  const NormalLaw unknown = static_cast<NormalLaw>(99);
  EXPECT_FALSE(IsRegistered(unknown));
  EXPECT_EQ(ToString(unknown), "?");
  ContactModel c;
  c.normal_law = unknown;
  std::vector<std::string> d;
  c.Validate(&d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "ContactModel::normal_law = 99, violated constraint: one of: area, hooke");
}

// The measurements report the force the kernel applied, to the bit: an undamped, frictionless
// pair at rest has f_n (kernel record) = f_n^e (ForEachContact) exactly, for every law.
TEST(NormalLaws, MeasuredElasticForceIsTheKernelsForce) {
  ForEachNormalLaw([&](auto law) {
    WorldDef def;
    def.contact.normal_law = decltype(law)::kKind;
    def.contact.normal_stiffness = 1.0e5;
    def.contact.tangential_law = TangentialLaw::kNone;
    def.time_step = 1e-4;
    def.skin = 0.1;
    std::vector<ParticleDef> p(2);
    p[0].radius = 0.5;
    p[1].radius = 0.37;
    p[1].position = {0.861214, 0.0123};  // here k A / L_c and k (A / L_c) differ in the last bit
    const World w(def, p, {});
    const std::vector<ContactInfo> c = w.Contacts();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_GT(c[0].overlap, 0.0);
    EXPECT_EQ(c[0].normal_force, c[0].elastic_normal_force) << ToString(def.contact.normal_law);
  });
}

}  // namespace
}  // namespace dem
