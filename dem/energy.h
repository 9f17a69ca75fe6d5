// dem/energy.h
// Energy accounting. Energies are per unit thickness [J/m = N], like forces (2D convention).
//
// Balance checked by tests/dem/energy_balance_test.cc:
//   boundary_work + external_work = (Stored(t) - Stored(0)) + dissipated,  to O(dt^2).
//
// How each term is integrated in time (consistent with the integrators):
// * Sliding (friction) work: per step and contact, with the trial spring xi* = xi_old + du and
//   the capped xi_new, D = k_t (xi_old + xi_new)/2 (xi* - xi_new): the trapezoidal work of the
//   spring force on du minus the change of 1/2 k_t xi^2. Spring energy left when a contact
//   opens (xi reset, Cundall-Strack) is counted here too, and so is the same work of the
//   rolling spring theta_r with k_r (rolling_law.h).
// * Viscous power (Eq. 8 dashpots incl. the part removed by the no-tension clip, Eq. 9 wall
//   dashpots, the walls' own dashpots c_w s'^2, global drag): evaluated at every force
//   evaluation, integrated with the trapezoidal rule.
// * Boundary work: mobile walls F_applied (s_new - s_old) (F_applied is held over the step);
//   prescribed walls the trapezoidal mean of F_particles times the step displacement.
// * Stored energy is evaluated at the current state (World::Stored, with each law's Energy from
//   contact_law.h).
#pragma once

namespace dem {

struct EnergyLedger {             // accumulated since the World was built [J/m]
  double friction = 0.0;          // sliding (and rolling, rolling_law.h) work at capped contacts
  double viscous_contacts = 0.0;  // Eq. 8 pair dashpots
  double viscous_walls = 0.0;     // Eq. 9 disk-wall dashpots
  double wall_dashpots = 0.0;     // c_w s'^2 of mobile walls
  double drag = 0.0;              // global viscous drag
  double boundary_work = 0.0;     // work done ON the system by the walls
  double external_work = 0.0;     // work of the per-particle external forces
  double Dissipated() const {
    return friction + viscous_contacts + viscous_walls + wall_dashpots + drag;
  }
};

struct StoredEnergy {                  // [J/m]
  double kinetic_translational = 0.0;  // sum m v^2 / 2
  double kinetic_rotational = 0.0;     // sum I omega^2 / 2
  double wall_kinetic = 0.0;           // sum M_w s'^2 / 2 (mobile walls)
  double normal_elastic = 0.0;         // the law's Energy (contact_law.h): Hooke k_n delta^2 / 2,
                                       // area law (k_n/L_c) int A ddelta
  double tangential_elastic = 0.0;     // k_t xi^2 / 2, pairs and walls
  double wall_elastic = 0.0;           // k_n delta^2 / 2 of disk-wall contacts (Eq. 9)
  double rolling_elastic = 0.0;        // k_r theta_r^2 / 2, pairs and walls (rolling_law.h)
  double gravitational = 0.0;          // -sum m g.x (0 without gravity)
  double Kinetic() const { return kinetic_translational + kinetic_rotational + wall_kinetic; }
  double Total() const {
    return Kinetic() + normal_elastic + tangential_elastic + wall_elastic + rolling_elastic +
           gravitational;
  }
};

}  // namespace dem
