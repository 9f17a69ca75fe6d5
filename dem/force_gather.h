// dem/force_gather.h  (internal to dem/)
// The force sums of a threaded step (numerics.threads > 1, issue 14). The contact kernels write
// each contact's force on disk i and its two torque terms to the contact's slot (ForceSlots);
// SumContactForces then adds them up per disk in exactly the order of the serial kernels'
// scatter (force_kernels.h): the body force, the pair contacts in contact-list order, then the
// disk-wall contacts in theirs. The pair list is sorted by key (id_i, id_j) with id_i < id_j, so
// the pairs where disk k is j (keys (id_i, id_k), id_i < id_k) all come before those where it is
// i (keys (id_k, *)), the latter forming one block: the order is the j-side pairs by ascending
// index, then the i-side block, then the wall block. Every sum is the serial one, addition for
// addition, so a run is bit-identical for any number of threads and to the serial scatter.
// (A contact that does not touch holds +0 in its slots; the serial scatter skips it. Adding +0
// changes nothing but the sign of a sum that is -0, and a sum that starts from +0 or a non-zero
// body force can never be -0: an exact cancellation rounds to +0.)
#pragma once

#include <cstdint>
#include <vector>

#include "dem/contact_list.h"

namespace dem::internal {

// One pair contact's slot: force f_c on disk i [N] (disk j receives -f_c), and the torque terms
// l_i f_t, l_j f_t subtracted from disks i and j [N m] (Eq. 10). The four side by side: the
// kernel writes a contact's slot with one store and the sums read it from one cache line (four
// separate arrays cost the per-disk sums three lines per contact); aligned to 32 bytes, a slot
// never straddles two lines.
struct alignas(32) PairSlot {
  double fx, fy, torque_i, torque_j;
};
// One disk-wall contact's slot: force on the disk [N] and the torque term gap f_t, subtracted
// [N m].
struct WallSlot {
  double fx, fy, torque;
};
struct ForceSlots {
  std::vector<PairSlot> pair;  // by pair contact
  std::vector<WallSlot> wall;  // by disk-wall contact
};

// Which contacts each disk slot sums, and in which order (rebuilt with the contact lists).
struct ForceGather {
  std::vector<std::uint32_t> j_start, j_items;  // per slot k: the pairs with j == k, ascending
  std::vector<std::uint32_t> i_begin, i_end;    // per slot k: the pairs with i == k
  std::vector<std::uint32_t> w_begin, w_end;    // per slot k: the disk-wall contacts of k
  bool stale = true;                            // the lists changed since Build

  // Indexes the lists for n disk slots and sizes the slots (zero-filled).
  void Build(const ContactList& pairs,
             const ContactList& walls,
             std::size_t n,
             ForceSlots* slots);
  std::size_t Bytes() const;  // memory held [bytes]
};

// Adds the contact forces of slot k to *fx, *fy, *torque (which hold the body force and 0 on
// entry), in the serial scatter's order.
inline void SumContactForces(const ForceGather& g,
                             const ForceSlots& s,
                             std::size_t k,
                             double* fx,
                             double* fy,
                             double* torque) {
  double f_x = *fx, f_y = *fy, t = *torque;
  const PairSlot* __restrict ps = s.pair.data();
  for (std::uint32_t q = g.j_start[k]; q < g.j_start[k + 1]; ++q) {
    const PairSlot& c = ps[g.j_items[q]];
    f_x -= c.fx;
    f_y -= c.fy;
    t -= c.torque_j;
  }
  for (std::uint32_t q = g.i_begin[k]; q < g.i_end[k]; ++q) {
    const PairSlot& c = ps[q];
    f_x += c.fx;
    f_y += c.fy;
    t -= c.torque_i;
  }
  const WallSlot* __restrict ws = s.wall.data();
  for (std::uint32_t q = g.w_begin[k]; q < g.w_end[k]; ++q) {
    const WallSlot& c = ws[q];
    f_x += c.fx;
    f_y += c.fy;
    t -= c.torque;
  }
  *fx = f_x;
  *fy = f_y;
  *torque = t;
}

}  // namespace dem::internal
