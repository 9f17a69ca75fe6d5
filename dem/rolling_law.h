// dem/rolling_law.h
// Optional rolling resistance: a contact torque that opposes the relative rotation of two
// touching disks (or of a disk on a wall), elastic up to a limit and perfectly plastic beyond.
//
// Model: the elastic-plastic spring-dashpot rolling model, "model type C" of Ai, Chen, Rotter &
// Ooi, Powder Technol. 206, 269 (2011), without its optional viscous damping torque, with the
// rolling stiffness of Iwashita & Oda, J. Eng. Mech. 124, 285 (1998): the form LIGGGHTS calls
// `rolling_friction epsd2`. In 2D, as Estrada, Azema, Radjai & Taboada, Phys. Rev. E 84, 011306
// (2011) use it to measure the shear strength of disk packings against the rolling coefficient:
//
//   relative rolling rotation  d theta_r = d phi_i - d phi_j                          [rad]
//   rolling radius             R_r = R_i R_j / (R_i + R_j)                            [m]
//   rolling stiffness          k_r = k_t R_r^2 (Iwashita & Oda)                       [N m/rad]
//   spring                     M_r = -k_r theta_r,  theta_r += d theta_r              [N m]
//   limit                      |M_r| <= mu_r R_r f_n^e (full mobilisation)
//   torques                    +M_r on i, -M_r on j: the pair's angular momentum is kept
//
// mu_r = ContactModel::rolling_friction [-]; f_n^e is the elastic normal force, as for the
// Coulomb cap (contact_law.h: CundallStrack). Ai et al.'s own k_r = 2.25 k_n mu_r^2 R_r^2 is
// fitted to 3D spheres; k_t R_r^2 has k_r / I = 2 k_t (R_r/R)^2 / m, at most the tangential
// spring's rotational frequency, so the time-step limit grows by a known factor
// (dem/biaxial/definition.cc, DtLimit). theta_r is stored per contact (ContactList::rolling),
// carried over neighbour rebuilds, saved in checkpoints, and reset to 0 when the contact opens.
// A rigid rotation of the pair leaves d theta_r = 0 (objective); relabelling i and j flips the
// signs of theta_r and M_r together, so the torque on each disk is the same.
//
// Energy (dem/energy.h): the spring stores k_r theta_r^2 / 2 (StoredEnergy::rolling_elastic);
// the work removed at the limit, k_r (theta_old + theta_new)/2 (theta_trial - theta_new) per step,
// and the spring energy left when a contact opens are dissipated and counted with the sliding
// work in EnergyLedger::friction. The update is the Cundall-Strack one with (theta, M) for
// (xi, f_t), so it is that function (contact_law.h).
//
// Walls (a wall does not turn): d theta_r = d phi_i, R_r = R_i (a wall is a disk of infinite
// radius), applied only where the wall has Coulomb friction (ContactModel::HasWallRolling): a
// frictionless wall, like the lab's, exerts no torque of any kind.
#pragma once

#include <cstdint>

#include "dem/contact_law.h"

namespace dem {

struct RollingResistance {
  // R_r = R_i R_j / (R_i + R_j) [m] (Ai et al. 2011).
  static double Radius(double r_i, double r_j) { return r_i * r_j / (r_i + r_j); }
  // k_r = k_t R_r^2 [N m / rad], k_t [N/m].
  static double Stiffness(double k_t, double r_r) { return k_t * r_r * r_r; }
  // Limit torque mu_r R_r f_n^e [N m].
  static double Limit(double mu_r, double r_r, double f_el) { return mu_r * r_r * f_el; }
  // Advances the spring *theta [rad] by d_theta [rad] against the limit `cap` [N m]; returns the
  // torque M_r = -k_r theta on disk i [N m], adds the plastic work to *dissipated [J/m] and sets
  // *rolling when the torque is at the limit.
  static double Torque(double d_theta, double cap, double k_r, double* theta, double* dissipated,
                       std::uint8_t* rolling) {
    return CundallStrack(d_theta, cap, k_r, theta, dissipated, rolling);
  }
  // k_r theta^2 / 2 [J/m].
  static double Energy(double k_r, double theta) { return SpringEnergy(k_r, theta); }
};

}  // namespace dem
