// dem/neighbor_search.h
// Cell grid plus Verlet skin, O(N) per rebuild. Candidate pairs are those with
// d < R_i + R_j + skin; disk-wall candidates those with gap < R + skin. The list stays valid while
// no contact can have been missed:  2 max|dx_particle| <= skin  and
// max|dx_particle| + max|ds_wall| <= skin, displacements measured since the last rebuild.
// Rebuilds carry the tangential history over (contact_list.h).
#pragma once

#include <cstdint>
#include <vector>

#include "dem/contact_list.h"
#include "dem/particles.h"
#include "dem/walls.h"

namespace dem {

class NeighborSearch {
 public:
  NeighborSearch() = default;
  explicit NeighborSearch(double skin) : skin_(skin) {}

  bool NeedsRebuild(const Particles& p, const std::vector<Wall>& walls) const;
  // The same in two parts, for disks split over threads: the largest squared displacement
  // since the last rebuild of disks [begin, end) [m^2] (+inf before the first rebuild), and the
  // test given the largest over all disks.
  double MaxDisplacement2(const Particles& p, std::size_t begin, std::size_t end) const;
  bool NeedsRebuild(double max_displacement2, const std::vector<Wall>& walls) const;

  // Rebuilds both lists from the current positions; history (xi) is carried over for lists that
  // have it (non-empty xi or with_*_history true).
  void Rebuild(const Particles& p,
               const std::vector<Wall>& walls,
               bool with_pair_history,
               bool with_wall_history,
               ContactList* pairs,
               ContactList* wall_contacts);

  // Keys of the next rebuilds: by the disks' ids (default) or by their slots (a world whose slots
  // are re-sorted, spatial_sort.h: the list is then in storage order).
  void set_slot_keys(bool slot_keys) { slot_keys_ = slot_keys; }

  double skin() const { return skin_; }
  std::int64_t rebuild_count() const { return rebuild_count_; }
  std::size_t Bytes() const;  // memory held by the reference positions and the scratch [bytes]

  // Reference positions at the last rebuild (checkpointed so a restored run rebuilds at the same
  // steps as an uninterrupted one).
  std::vector<double>& x_ref() { return x_ref_; }
  std::vector<double>& y_ref() { return y_ref_; }
  std::vector<double>& s_ref() { return s_ref_; }
  std::int64_t& mutable_rebuild_count() { return rebuild_count_; }

 private:
  double skin_ = 0.0;  // [m]
  bool slot_keys_ = false;
  std::int64_t rebuild_count_ = 0;
  std::vector<double> x_ref_, y_ref_, s_ref_;
  // Scratch (kept to avoid reallocation).
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_;
  struct Candidate {
    std::uint64_t key;
    std::uint32_t i, j;
  };
  std::vector<Candidate> scratch_;
  static ContactList SortedList(std::vector<Candidate>* candidates);
};

}  // namespace dem
