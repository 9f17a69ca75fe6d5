// dem/contact_model.h
// Contact-law parameters (a "species" in MercuryDPM terms), composed from independent parts
// chosen at run time (LAMMPS GRANULAR style): normal law, tangential law, damping, walls.
//
// Units: SI-like and consistent. The engine is 2D; a disk is a cylinder of unit thickness, so a
// "mass density" is mass per unit area [kg/m^2], forces are [N] (per unit thickness), k_n and
// k_t are [N/m], and 2D stresses are forces per unit length [N/m] (docs/design.md §1).
//
// Sign conventions for a pair (i, j): n = (x_i - x_j)/|x_i - x_j| points from j to i,
// t = perp(n) = (-n_y, n_x); v_n = (v_i - v_j).n (< 0 while approaching);
// v_t = (v_i - v_j).t - (l_i w_i + l_j w_j) (Eq. 6 with branch vectors R_i = -l_i n, R_j = l_j n).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dem/contact_law.h"  // NormalLaw, its string table and the laws themselves
#include "dem/enum_names.h"

namespace dem {

enum class TangentialLaw {
  kNone,           // frictionless: no tangential history stored or computed
  kCundallStrack,  // scalar spring f_t = -k_t xi with the Coulomb cap |f_t| <= mu f_n (Eqs. 4-5)
  // The same spring and cap, with xi advanced so that it is a function of the configuration
  // while the contact sticks (McNamara, Garcia-Rojo & Herrmann, PRE 77, 031304 (2008));
  // tangential_law.h.
  kPathIndependent,
};

// The string table of TangentialLaw.
inline constexpr std::array<EnumName<TangentialLaw>, 3> kTangentialLawNames{{
    {TangentialLaw::kNone, "none"},
    {TangentialLaw::kCundallStrack, "cundall-strack"},
    {TangentialLaw::kPathIndependent, "path-independent"},
}};
// The laws of a frictional material (what a scene's material.tangential_law may name; a
// frictionless material is friction: 0).
inline constexpr std::array<EnumName<TangentialLaw>, 2> kFrictionalTangentialLawNames{{
    kTangentialLawNames[1],
    kTangentialLawNames[2],
}};
constexpr std::string_view ToString(TangentialLaw law) { return NameOf(kTangentialLawNames, law); }
constexpr std::optional<TangentialLaw> TangentialLawFromString(std::string_view s) {
  return ValueOf(kTangentialLawNames, s);
}

struct ContactModel {
  NormalLaw normal_law = NormalLaw::kOverlapArea;  // one of the laws registered in contact_law.h
  // k_n [N/m], > 0. Paper Fig. 1: 2e6 N/m. Also the disk-wall stiffness of Eq. 9.
  double normal_stiffness = 1.0e6;

  TangentialLaw tangential_law = TangentialLaw::kCundallStrack;
  // k_t [N/m], > 0 when friction is on. The paper varies k_t/k_n from 1e-3 to above 1.
  double tangential_stiffness = 1.0e5;
  // mu [-], >= 0 (mu_s = mu_d, Sec. II). 0 switches the tangential spring off entirely.
  double friction_coefficient = 0.5;

  // Viscous damping of Eq. 8, f_v = -m_eff (gamma_n v_n n + gamma_t v_t t), m_eff the reduced
  // mass. gamma_n, gamma_t [1/s], >= 0; express them in units of 1/t_s (stability.h).
  // The total normal force is clipped at zero (no attraction); the clipped part is accounted as
  // viscous dissipation so the energy balance still closes.
  double normal_damping = 0.0;
  double tangential_damping = 0.0;

  // Disk-wall contact, Eq. 9: f_b = (k_n delta + gamma_b m v_b) along the wall's inward normal,
  // with m the disk mass and v_b the penetration rate. gamma_b [1/s], >= 0.
  double wall_damping = 0.0;
  // Optional Coulomb friction on walls (the paper's walls are frictionless), same k_t. [-], >= 0.
  double wall_friction_coefficient = 0.0;
  // Optional rolling resistance mu_r [-], >= 0 (rolling_law.h): a torque -k_r theta_r, k_r =
  // k_t R_r^2, capped at mu_r R_r f_n^e. Needs friction (it uses k_t); 0: none, and the kernels
  // are those without it.
  double rolling_friction = 0.0;

  bool HasFriction() const {
    return tangential_law != TangentialLaw::kNone && friction_coefficient > 0.0;
  }
  bool HasWallFriction() const {
    return tangential_law != TangentialLaw::kNone && wall_friction_coefficient > 0.0;
  }
  bool HasRolling() const { return HasFriction() && rolling_friction > 0.0; }
  bool HasWallRolling() const { return HasWallFriction() && rolling_friction > 0.0; }
  bool HasDamping() const { return normal_damping > 0.0 || tangential_damping > 0.0; }

  // Appends one diagnostic per violated constraint ("field = value, violated constraint: ...").
  void Validate(std::vector<std::string>* diagnostics) const;
};

// Linear spring-dashpot pair (Hooke + Eq. 8 normal damping), unclipped closed forms:
//   m_eff delta'' + m_eff gamma_n delta' + k_n delta = 0,  omega_0^2 = k_n / m_eff,
//   t_c = pi / sqrt(omega_0^2 - gamma_n^2 / 4),  e = exp(-gamma_n t_c / 2).
// Returns 0 if the pair is overdamped.
double LinearContactTime(double normal_stiffness, double normal_damping, double reduced_mass);
double LinearRestitution(double normal_stiffness, double normal_damping, double reduced_mass);
// Restitution actually obtained when the total normal force is clipped at zero (the engine's
// choice): the disks separate when f_n = 0, which happens at omega_d t* = pi - atan(2 zeta
// sqrt(1 - zeta^2) / (1 - 2 zeta^2)), zeta = gamma_n / (2 omega_0); e = |v(t*)| / v_0.
double LinearRestitutionClipped(double normal_stiffness,
                                double normal_damping,
                                double reduced_mass);
// Inverse: (t_c, e) -> (k_n, gamma_n) for a reduced mass (MercuryDPM's
// setCollisionTimeAndRestitutionCoefficient): gamma_n = -2 ln(e) / t_c,
// k_n = m_eff (pi^2 / t_c^2 + gamma_n^2 / 4).
struct SpringDashpot {
  double stiffness;  // [N/m]
  double damping;    // gamma_n [1/s]
};
SpringDashpot LinearContactFromCollision(double contact_time,
                                         double restitution,
                                         double reduced_mass);

}  // namespace dem
