// dem/contact_list.h
// One contiguous, key-sorted list of candidate contacts (pairs within the Verlet skin, or
// disk-wall candidates), structure of arrays. History survives neighbour-list rebuilds by a linear
// merge of the old and new sorted key lists (Box2D id matching; STYLE Part 2 §3).
//
// Pair orientation is canonical: id_i < id_j, and n points from j to i (contact_model.h).
// Relabelling the two disks negates n and t; the scalar xi along t and f_t along t are then
// unchanged (both factors flip), so the force vector on each disk is the same.
// Wall candidates use key = (id << 32) | wall_index and j = wall index.
#pragma once

#include <cstdint>
#include <vector>

namespace dem {

constexpr std::uint64_t PairKey(std::uint32_t id_i, std::uint32_t id_j) {
  return (std::uint64_t{id_i} << 32) | id_j;
}

struct ContactList {
  std::vector<std::uint64_t> key;  // sorted ascending
  std::vector<std::uint32_t> i;    // slot of disk i
  std::vector<std::uint32_t> j;    // slot of disk j, or wall index
  // Tangential spring xi along t [m] (Eqs. 4-5); stored only when friction is on, else empty.
  std::vector<double> xi;
  // Rolling spring theta_r [rad] (rolling_law.h); stored only with rolling resistance, else empty.
  std::vector<double> rolling;
  // Per-pair constants, filled at each rebuild (pairs only; they spare the kernel divisions):
  std::vector<double> reduced_mass;        // m_eff = (1/m_i + 1/m_j)^-1 [kg] (Eq. 8)
  std::vector<double> inv_contact_length;  // 1 / L_c = 1 / (R_i + R_j) [1/m] (Eq. 3)
  // From the last force evaluation (0 for candidates that do not touch):
  std::vector<double> normal_force;      // total f_n on i along n, >= 0 [N]
  std::vector<double> tangential_force;  // total f_t on i along t (elastic + viscous) [N]
  std::vector<std::uint8_t> sliding;     // 1 if |f_t^e| = mu f_n^e (capped this step)

  std::size_t size() const { return key.size(); }
  void Resize(std::size_t n, bool with_history);
};

// Fills reduced_mass and inv_contact_length from the particles' masses and radii.
struct Particles;
void FillPairConstants(const Particles& p, ContactList* pairs);

// For each key in next_keys, copies the history value of the same key in previous (both sorted
// ascending), or 0 for a new contact. One linear merge, no hashing.
void CarryOverHistory(const std::vector<std::uint64_t>& previous_keys,
                      const std::vector<double>& previous_xi,
                      const std::vector<std::uint64_t>& next_keys,
                      std::vector<double>* next_xi);

}  // namespace dem
