// dem/stability.cc
#include "dem/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dem/contact_law.h"
#include "dem/rolling_law.h"
#include "dem/tangential_law.h"
#include "dem/world.h"

namespace dem {

double CharacteristicTime(double mean_mass, double k_n) { return std::sqrt(mean_mass / k_n); }

double CriticalOmegaDt(IntegratorType type) {
  return type == IntegratorType::kGear5 ? kGear5CriticalOmegaDt : kVerletCriticalOmegaDt;
}

double StableTimeStepBound(IntegratorType type, double k_max, double m_min) {
  return CriticalOmegaDt(type) / std::sqrt(4.0 * k_max / m_min);
}

namespace {
// The overlap delta of disks i, j, with the centre distance R_i + R_j - delta.
PairOverlap PairOverlapOf(const Particles& p, std::uint32_t i, std::uint32_t j, double delta) {
  const double r_i = p.radius[i], r_j = p.radius[j];
  return MakePairOverlap(r_i, r_j, delta, r_i + r_j - delta);
}
}  // namespace

StabilityEstimate EstimateStability(const World& world) {
  const Particles& p = world.particles();
  const ContactModel& c = world.def().contact;
  const bool friction = c.HasFriction() || c.HasWallFriction();
  StabilityEstimate est;
  std::vector<double> row(p.size(), 0.0);  // Gershgorin row sums
  double w2_contact = 0.0;
  world.ForEachContact([&](const ContactInfo& ci) {
    const double im_i = p.inv_mass[ci.i];
    const double k_tan = ci.with_wall ? LinearSpring::Stiffness(c.normal_stiffness)  // Eq. 9
                                      : TangentStiffness(c.normal_law,
                                                         c.normal_stiffness,
                                                         PairOverlapOf(p, ci.i, ci.j, ci.overlap));
    est.max_stiffness = std::max(est.max_stiffness, k_tan);
    const double im_j = ci.with_wall ? 0.0 : p.inv_mass[ci.j];
    w2_contact = std::max(w2_contact, k_tan * (im_i + im_j));
    double k_row = k_tan;
    if (friction) {
      const double ii_i = p.inv_inertia[ci.i], ii_j = ci.with_wall ? 0.0 : p.inv_inertia[ci.j];
      // The spring's arms and factor (tangential_law.h): the contact point is at a / alpha.
      const double b_i = Length(ci.branch_i), b_j = Length(ci.branch_j);
      const TangentialArms arm =
          ci.with_wall
              ? TangentialArms{b_i, 0.0, 1.0}
              : PairArms(c.tangential_law, p.radius[ci.i], p.radius[ci.j], b_i, b_j, b_i + b_j);
      const double l_i = arm.a_i, l_j = arm.a_j, a2 = arm.alpha * arm.alpha;
      double w2_t =
          c.tangential_stiffness * (a2 * (im_i + im_j) + l_i * l_i * ii_i + l_j * l_j * ii_j);
      if (ci.with_wall ? c.HasWallRolling() : c.HasRolling()) {
        // The rolling spring k_r = k_t R_r^2 on the same rotations (rolling_law.h), added.
        const double r_r = ci.with_wall ? p.radius[ci.i]
                                        : RollingResistance::Radius(p.radius[ci.i], p.radius[ci.j]);
        w2_t += RollingResistance::Stiffness(c.tangential_stiffness, r_r) * (ii_i + ii_j);
      }
      w2_contact = std::max(w2_contact, w2_t);
      k_row += c.tangential_stiffness;
    }
    row[ci.i] += k_row * (im_i + std::sqrt(im_i * im_j));
    if (!ci.with_wall) row[ci.j] += k_row * (im_j + std::sqrt(im_i * im_j));
  });
  double w2_net = w2_contact;
  for (double r : row) w2_net = std::max(w2_net, r);
  est.omega_contact = std::sqrt(w2_contact);
  est.omega_network = std::sqrt(w2_net);
  est.dt_limit = w2_net > 0 ? CriticalOmegaDt(world.def().integrator) / est.omega_network
                            : std::numeric_limits<double>::infinity();
  est.stable = world.def().time_step < est.dt_limit;
  return est;
}

}  // namespace dem
