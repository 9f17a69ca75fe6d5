// tests/dem/contact_law_test.cc
// Pure parts of the contact model: the Cundall-Strack cap (Eqs. 4-5), history carry-over across
// rebuilds, the enum string round trips and the linear spring-dashpot closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact_list.h"
#include "dem/contact_model.h"
#include "dem/force_kernels.h"
#include "dem/integrator.h"

namespace dem {
namespace {

TEST(CundallStrack, SticksBelowTheCapAndHoldsExactlyMuFnWhenSliding) {
  const double k_t = 100.0, cap = 0.5 * 10.0;  // mu f_n = 5
  double xi = 0.0, friction = 0.0;
  std::uint8_t sliding = 9;
  EXPECT_DOUBLE_EQ(internal::CundallStrack(0.01, cap, k_t, &xi, &friction, &sliding), -1.0);
  EXPECT_EQ(sliding, 0);
  EXPECT_EQ(friction, 0.0);
  EXPECT_DOUBLE_EQ(xi, 0.01);
  // Push past the cap: |f_t| = mu f_n exactly, spring holds the cap.
  const double f = internal::CundallStrack(0.1, cap, k_t, &xi, &friction, &sliding);
  EXPECT_EQ(f, -cap);
  EXPECT_EQ(sliding, 1);
  EXPECT_DOUBLE_EQ(xi, cap / k_t);
  // Sliding work: k_t (xi_old + xi_new)/2 (xi_trial - xi_new) = 100 * 0.03 * 0.06.
  EXPECT_NEAR(friction, 100.0 * 0.5 * (0.01 + 0.05) * (0.11 - 0.05), 1e-14);
  // Reverse: unloads elastically first.
  EXPECT_DOUBLE_EQ(internal::CundallStrack(-0.02, cap, k_t, &xi, &friction, &sliding), -3.0);
  EXPECT_EQ(sliding, 0);
  // Negative side caps symmetrically.
  EXPECT_EQ(internal::CundallStrack(-1.0, cap, k_t, &xi, &friction, &sliding), cap);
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

}  // namespace
}  // namespace dem
