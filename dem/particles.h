// dem/particles.h
// Disks in structure-of-arrays form: one array per field, so each loop streams only the fields it
// touches (STYLE Part 2 §3). Index k is a storage slot; id[k] is the particle's stable identity.
// Contact keys use ids, never slots. (Slots are not re-sorted yet, so today id[k] == k for a
// scene built from a list; code never relies on it.)
//
// Disks are unit-thickness cylinders: m = rho pi R^2 with rho a mass per area [kg/m^2],
// I = m R^2 / 2 (docs/design.md §1, Eq. 10).
#pragma once

#include <cstdint>
#include <vector>

#include "dem/vec2.h"

namespace dem {

// Scene content for one disk (a Def: plain aggregate with defaults).
struct ParticleDef {
  Vec2 position;                  // centre [m]
  double radius = 0.0;            // R [m], > 0
  Vec2 velocity;                  // [m/s]
  double angular_velocity = 0.0;  // omega [rad/s], counter-clockwise positive
  double angle = 0.0;             // phi [rad]
  // Mass per area [kg/m^2]; <= 0 means "use WorldDef::density".
  double density = 0.0;
  bool fixed = false;           // infinite mass and inertia: never moves (a grain-shaped obstacle)
  bool fixed_rotation = false;  // infinite inertia only (used by the stick-slip test)
};

struct Particles {
  std::vector<std::uint32_t> id;
  // Hot kinematic state (the integrator advances these).
  std::vector<double> x, y;    // centre [m]
  std::vector<double> angle;   // phi [rad]
  std::vector<double> vx, vy;  // [m/s]
  std::vector<double> omega;   // [rad/s]
  // Accumulated this step.
  std::vector<double> fx, fy;  // [N]
  std::vector<double> torque;  // [N m]
  // Constant per particle.
  std::vector<double> radius;       // [m]
  std::vector<double> inv_radius;   // 1 / R [1/m]
  std::vector<double> mass;         // [kg]; finite even for fixed disks (used by Eq. 9 damping)
  std::vector<double> inv_mass;     // 0 for fixed disks [1/kg]
  std::vector<double> inv_inertia;  // 2 / (m R^2); 0 for fixed or rotation-locked [1/(kg m^2)]
  // Optional constant external force per disk [N] (tests, point loads); work is accounted.
  std::vector<double> ext_fx, ext_fy;

  std::size_t size() const { return x.size(); }
  void Resize(std::size_t n);
};

inline void Particles::Resize(std::size_t n) {
  for (auto* v : {&x,
                  &y,
                  &angle,
                  &vx,
                  &vy,
                  &omega,
                  &fx,
                  &fy,
                  &torque,
                  &radius,
                  &inv_radius,
                  &mass,
                  &inv_mass,
                  &inv_inertia,
                  &ext_fx,
                  &ext_fy}) {
    v->assign(n, 0.0);
  }
  id.assign(n, 0);
}

}  // namespace dem
