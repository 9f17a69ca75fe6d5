// dem/tangential_law.h
// The kinematics of the tangential spring: how the relative motion of two disks advances the
// spring xi [m], and how the spring force f_t = -k_t xi [N] acts back on the disks. The spring
// itself, with its Coulomb cap and friction work, is CundallStrack() of contact_law.h, shared by
// both laws; docs/contact_laws.md has the equations and where they come from.
//
// For a pair (i, j) with n from j to i, t = perp(n), centre distance d, each law gives three
// numbers (TangentialArms): the lever arms a_i, a_j [m] and the factor alpha [-] of
//
//   dxi = alpha (du_i - du_j).t - (a_i dphi_i + a_j dphi_j)     (the step's spring increment)
//   force on i: +alpha f_t t, on j: -alpha f_t t;  torques: -a_i f_t on i, -a_j f_t on j
//
// so that the work of the contact forces on any motion is f_t dxi (the spring's energy changes
// by exactly what the forces do, and what the cap removes is the friction of energy.h).
//
//   cundall-strack    a = l_i, l_j (centre to the lens-chord midpoint), alpha = 1: paper
//                     Eqs. 4-6. The arms change with the overlap, so xi is not a function of the
//                     configuration: a closed loop (squeeze, rotate, release, rotate back)
//                     leaves a spring, hence a force, behind.
//   path-independent  a = R_i, R_j, alpha = (R_i + R_j) / d: dxi = (R_i + R_j) dtheta -
//                     R_i dphi_i - R_j dphi_j, theta the angle of n, an exact differential, so
//                     while the contact sticks xi = (R_i + R_j) Delta theta - R_i Delta phi_i
//                     - R_j Delta phi_j depends on the configuration only. McNamara,
//                     Garcia-Rojo & Herrmann, PRE 77, 031304 (2008), as YADE implements it
//                     (ScGeom::getIncidentVel, avoidGranularRatcheting), here with alpha also
//                     in the forces as the paper asks (YADE omits it there).
//
// Disk-wall contacts (walls move along their normal only): alpha = 1 and a = the gap to the wall
// plane (cundall-strack) or the radius R (path-independent, xi = Delta x.t - R Delta phi).
//
// Dispatch as for the normal laws: WithTangentialLaw(kind, f) calls f(Law{}) once, when the World
// is built, and the kernels are instantiated on it (force_kernels.h). TangentialLaw::kNone maps
// to CundallStrackLaw: without friction the kernels never read the arms.
#pragma once

#include <string_view>

#include "dem/contact_model.h"

namespace dem {

struct TangentialArms {
  double a_i, a_j;  // lever arms of the rotations and of the torques [m]
  double alpha;     // factor on the relative translation and on the force on the centres [-]
};

struct CundallStrackLaw {
  static constexpr TangentialLaw kKind = TangentialLaw::kCundallStrack;
  static constexpr bool kScaled = false;  // alpha = 1: the kernel skips the product
  // l_i, l_j: the branch lengths to the chord midpoint (contact_geometry.h); Eq. 6.
  static TangentialArms Pair(
      double /*r_i*/, double /*r_j*/, double l_i, double l_j, double /*inv_d*/) {
    return {l_i, l_j, 1.0};
  }
  static double WallArm(double /*radius*/, double gap) { return gap; }
};

struct PathIndependentLaw {
  static constexpr TangentialLaw kKind = TangentialLaw::kPathIndependent;
  static constexpr bool kScaled = true;
  // McNamara et al. (2008): arms R_i, R_j, alpha = (R_i + R_j) / d.
  static TangentialArms Pair(double r_i, double r_j, double /*l_i*/, double /*l_j*/, double inv_d) {
    return {r_i, r_j, (r_i + r_j) * inv_d};
  }
  static double WallArm(double radius, double /*gap*/) { return radius; }
};

// Calls f(Law{}) with the struct of `kind` (kNone: CundallStrackLaw, never used without
// friction) and returns what it returns.
template <typename F>
decltype(auto) WithTangentialLaw(TangentialLaw kind, F&& f) {
  if (kind == TangentialLaw::kPathIndependent) return f(PathIndependentLaw{});
  return f(CundallStrackLaw{});
}

// Run-time forms for callers outside the hot loop (contact records, the stability estimate).
inline TangentialArms PairArms(
    TangentialLaw kind, double r_i, double r_j, double l_i, double l_j, double d) {
  return WithTangentialLaw(
      kind, [&](auto law) { return decltype(law)::Pair(r_i, r_j, l_i, l_j, 1.0 / d); });
}
inline double WallArm(TangentialLaw kind, double radius, double gap) {
  return WithTangentialLaw(kind, [&](auto law) { return decltype(law)::WallArm(radius, gap); });
}

}  // namespace dem
