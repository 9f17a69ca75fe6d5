// dem/walls.h
// Planar walls as degrees of freedom.
//
// A wall is the line {x : x . n = s}, n its unit normal pointing INTO the domain (towards the
// disks it touches), s its position along n [m]. A disk of radius R at x penetrates it by
// delta = R - (x . n - s) when positive, and feels (Eq. 9, with n the inward normal)
//   f_b = (k_n delta + gamma_b m ddelta/dt) n,   ddelta/dt = s' - v . n   (clipped at >= 0),
// plus, optionally, Coulomb friction along t = perp(n) (ContactModel::wall_friction_coefficient).
//
// F_particles = sum of those normal forces over the wall's contacts [N] is the force the disks
// exert on the wall, positive when they push it outwards (compression positive).
//
// Motion:
//   kFixed       s constant.
//   kPrescribed  s' = velocity, set by the caller at any time (s advances by velocity * dt).
//   kMobile      M_w s'' = F_applied - F_particles - c_w s'   (sign convention: F_applied > 0
//                pushes the wall inwards, i.e. compresses the sample), integrated by the same
//                integrator as the disks. The caller sets F_applied before each Step(), e.g.
//                target stress * current wall length for a stress-controlled biaxial wall.
#pragma once

#include <cstdint>
#include <string_view>

#include "dem/vec2.h"

namespace dem {

enum class WallMotion { kFixed, kPrescribed, kMobile };
std::string_view ToString(WallMotion m);

struct WallDef {
  Vec2 normal{0.0, 1.0};  // inward unit normal (normalised on construction)
  double position = 0.0;  // s [m]
  WallMotion motion = WallMotion::kFixed;
  double velocity = 0.0;       // s' [m/s] (initial for mobile walls, imposed for prescribed ones)
  double mass = 0.0;           // M_w [kg], > 0 for mobile walls
  double damping = 0.0;        // c_w [N s/m], >= 0: the wall's own dashpot (mobile walls)
  double applied_force = 0.0;  // F_applied [N] (mobile walls)
};

// Runtime state of a wall (the World owns a vector of these).
struct Wall {
  Vec2 normal;
  WallMotion motion = WallMotion::kFixed;
  double mass = 0.0;           // [kg]
  double damping = 0.0;        // [N s/m]
  double applied_force = 0.0;  // [N]; caller-set
  // Kinematic state: Gear-5 keeps s and 5 time derivatives; Verlet uses s, s', s'', half-step s'.
  double s = 0.0;                  // position [m]
  double v = 0.0;                  // s' [m/s]
  double deriv[4] = {0, 0, 0, 0};  // s'', s''', s'''', s''''' (Gear); deriv[0] = s'' for Verlet
  double v_half = 0.0;             // Verlet half-step velocity [m/s]
  double step_displacement = 0.0;  // s(t + dt) - s(t) as predicted this step [m]
  // From the last force evaluation.
  double particle_force = 0.0;  // F_particles [N]
};

}  // namespace dem
