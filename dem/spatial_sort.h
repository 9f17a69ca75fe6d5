// dem/spatial_sort.h  (internal to dem/)
// Spatial re-sorting of the disks' storage (WorldDef::spatial_sort, issue 14): the slots are put
// in the order of the disks' cells on a grid, row by row (cy, then cx), so that disks close in
// space are close in memory and the contact kernel's reads of x[i], x[j], ... hit the cache: the
// pairs of one row of cells touch only that row and the next, a working set of a few rows
// (~3 sqrt(N) disks, ~1 MB at N = 10^6). The order is a pure function of the positions and the
// ids (ties between disks of one cell go by id): the same state sorts the same way at any number
// of threads. A space-filling curve (Morton, Z order) was measured and was slower than rows on
// these packings (bench/README.md): its jumps between blocks break the streaming of the rows.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/contact_list.h"
#include "dem/particles.h"

namespace dem::internal {

// The cell order of the disks on a grid of side `cell` [m] (> 0), cells counted from the lowest
// x and y: order[new slot] = old slot. Returns an empty vector when the storage is already in
// that order (nothing to move) or the positions are not finite (the health check reports them).
std::vector<std::uint32_t> CellOrder(const Particles& p, double cell);

// Applies order (new slot -> old slot) to a per-disk array.
template <typename T>
void Permute(const std::vector<std::uint32_t>& order, std::vector<T>* v) {
  if (v->size() != order.size()) return;  // an array that is not per disk (empty: unused)
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = (*v)[order[k]];
  v->swap(out);
}

// Applies order to every array of the disks (ids included: id[k] stays the identity of slot k).
void PermuteParticles(const std::vector<std::uint32_t>& order, Particles* p);

// Relabels the disk slots of a contact list after the disks moved (new_of_old[old slot] = new
// slot) and re-keys it by slot (SlotPairKey / the wall key), re-sorted by key, carrying xi along:
// the old list the next rebuild merges with (CarryOverHistory). A pair swaps i and j when the
// new slots reverse their order; xi along t is unchanged by the swap (contact_list.h).
void RelabelContacts(const std::vector<std::uint32_t>& new_of_old, bool pairs, ContactList* cl);

}  // namespace dem::internal
