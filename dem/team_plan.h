// dem/team_plan.h  (internal to dem/)
// Who computes and who adds up which contact in a threaded step (numerics.threads > 1, issue 14;
// world.cc, EvaluateForcesThreaded). Member m of the team owns the disks
// [disk_bound[m], disk_bound[m + 1]): it alone writes their forces, and predicts and corrects
// them, so that a disk's data stays in one core's cache through the step.
//
// The pair list is sorted by (i, j) with i < j in slots (neighbor_search.cc: ids, which are the
// slots in an unsorted world; spatial_sort.cc: slots). The contacts fall into whole blocks of
// `block` contacts, the blocks of the energy sums (world.cc):
//  * member m's body: blocks whose every contact joins two disks of m. In the second phase m
//    computes them and adds their forces to its disks at once (ScatterForces), as a serial step;
//  * the shared blocks, around each boundary between two members' disks: every other block. They
//    are computed in the first phase into slots (SlotForces), shared out among the members for
//    balance, and in the second phase each member adds the slots of its own disks.
// Each disk's force is then summed in the serial scatter's order, addition for addition: its
// body force, its contacts in list order, then its disk-wall contacts (from their slots, also
// filled in the first phase). For member m's disk k, every contact in the blocks before m's body
// lies in shared blocks (a body holds only its member's disks), and so does every contact after
// it; a member therefore adds the shared blocks before its body, its body, the shared blocks
// after it, its walls. A run is bit-identical for any number of threads and to the serial step.
// (A slot of a contact that does not touch holds +0, which the serial scatter skips: adding +0
// changes nothing but the sign of a sum that is -0, and a force sum that starts from +0 or a
// non-zero body force is never -0; subtracting +0 changes nothing.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "dem/contact_list.h"

namespace dem::internal {

// One pair contact's slot: force f_c on disk i [N] (disk j receives -f_c), and the torque terms
// l_i f_t, l_j f_t subtracted from disks i and j [N m] (Eq. 10); the four in one 32-byte line.
struct alignas(32) PairSlot {
  double fx, fy, torque_i, torque_j;
};
// One disk-wall contact's slot: force on the disk [N] and the torque term gap f_t, subtracted
// [N m]; its normal force on the wall [N], viscous power [W/m] and friction terms (the tangential
// spring's, the rolling spring's) [J/m], for the sums in list order (AddWallSums).
struct WallSlot {
  double fx, fy, torque;
  double normal, viscous, friction_a, friction_b;
};
struct ForceSlots {
  std::vector<PairSlot> pair;  // by shared pair contact (TeamPlan::shared_blocks give the slot)
  std::vector<WallSlot> wall;  // by disk-wall contact
};

// Blocks [begin, end) of the pair list.
struct BlockRange {
  std::size_t begin = 0, end = 0;
  bool empty() const { return begin >= end; }
};

struct TeamPlan {
  int members = 0;
  std::size_t disks = 0;                // n the plan was built for
  std::vector<std::size_t> disk_bound;  // members + 1: member m owns [disk_bound[m], [m + 1])
  // Per member: the disk-wall contacts [first, second) that may hold its disks (one run each in
  // a list sorted by disk; all of them otherwise: AddWallSlots filters), and those it computes
  // in the first phase (its own run; in an unsorted list the last member computes them all).
  std::vector<std::pair<std::size_t, std::size_t>> wall_range, wall_compute;
  std::vector<BlockRange> body;         // per member (may be empty)
  std::vector<BlockRange> shared;       // ascending, disjoint, not adjacent
  // Every shared block in list order, with the slot of its first contact; member m computes
  // entries [first_bound[m], first_bound[m + 1]) in the first phase, beside its wall contacts.
  std::vector<std::pair<std::size_t, std::size_t>> shared_blocks;
  std::vector<std::size_t> first_bound;  // members + 1
  std::size_t slot_count = 0;            // contacts in shared blocks
  bool stale = true;                     // the lists changed since Build

  // Plans for `members` members, n disks and the lists as they are. `block`: contacts per block;
  // `wall_weight`: the cost of a disk-wall candidate in pair candidates (the first phase's
  // balance). A pair list that is not sorted by (i, j), i < j, is planned as one shared range:
  // correct, not fast.
  void Build(const ContactList& pairs,
             const ContactList& walls,
             std::size_t n,
             int members,
             std::size_t block,
             double wall_weight);
  bool Fits(std::size_t n, int team) const { return !stale && members == team && disks == n; }
  std::size_t Bytes() const;  // memory held [bytes]
};

// Adds the slots of pair contacts [c0, c1) of the list (slot s0 holds contact c0's) to the disks
// of [d0, d1) among them, in list order: f_c to disk i, -f_c to disk j, the torque terms
// subtracted.
inline void AddPairSlots(const ContactList& pairs,
                         const PairSlot* __restrict slots,
                         std::size_t c0,
                         std::size_t c1,
                         std::size_t s0,
                         std::size_t d0,
                         std::size_t d1,
                         double* __restrict fx,
                         double* __restrict fy,
                         double* __restrict torque) {
  const std::uint32_t* __restrict ci = pairs.i.data();
  const std::uint32_t* __restrict cj = pairs.j.data();
  for (std::size_t c = c0; c < c1; ++c) {
    const std::size_t i = ci[c], j = cj[c];
    if (i >= d0 && i < d1) {  // a slot is read only by the members it concerns
      const PairSlot& s = slots[s0 + (c - c0)];
      fx[i] += s.fx;
      fy[i] += s.fy;
      torque[i] -= s.torque_i;
    }
    if (j >= d0 && j < d1) {
      const PairSlot& s = slots[s0 + (c - c0)];
      fx[j] -= s.fx;
      fy[j] -= s.fy;
      torque[j] -= s.torque_j;
    }
  }
}

// Adds the slots of disk-wall contacts [w0, w1) to the disks of [d0, d1) among them, in order.
inline void AddWallSlots(const ContactList& walls,
                         const WallSlot* __restrict slots,
                         std::size_t w0,
                         std::size_t w1,
                         std::size_t d0,
                         std::size_t d1,
                         double* __restrict fx,
                         double* __restrict fy,
                         double* __restrict torque) {
  for (std::size_t c = w0; c < w1; ++c) {
    const std::size_t i = walls.i[c];
    if (i < d0 || i >= d1) continue;
    torque[i] -= slots[c].torque;
    fx[i] += slots[c].fx;
    fy[i] += slots[c].fy;
  }
}

// The sums that the serial wall kernel takes as it goes (force_kernels.h, WallForces), from the
// slots, in list order: each wall's F_particles (set), the viscous power and the friction (added
// to *visc, *fric). Bit for bit the serial sums: a contact that does not touch holds +0, and
// adding +0 to a sum that is not -0 changes nothing (these sums start from +0).
template <typename WallT>
void AddWallSums(const ContactList& walls,
                 const WallSlot* __restrict slots,
                 std::vector<WallT>* wall_objects,
                 double* visc,
                 double* fric) {
  for (WallT& w : *wall_objects) w.particle_force = 0.0;
  double v = *visc, f = *fric;
  for (std::size_t c = 0; c < walls.size(); ++c) {
    const WallSlot& s = slots[c];
    (*wall_objects)[walls.j[c]].particle_force += s.normal;
    v += s.viscous;
    f += s.friction_a;
    f += s.friction_b;
  }
  *visc = v;
  *fric = f;
}

}  // namespace dem::internal
