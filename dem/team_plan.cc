// dem/team_plan.cc
#include "dem/team_plan.h"

#include <algorithm>

namespace dem::internal {

namespace {
// Whether the pairs are sorted by (i, j) with i < j: what the plan's ordering argument needs.
bool SortedPairs(const ContactList& pairs) {
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    if (pairs.i[c] >= pairs.j[c]) return false;
    if (c > 0 && pairs.i[c] < pairs.i[c - 1]) return false;
  }
  return true;
}
}  // namespace

void TeamPlan::Build(const ContactList& pairs,
                     const ContactList& walls,
                     std::size_t n,
                     int team,
                     std::size_t block,
                     double wall_weight) {
  const std::size_t m_count = static_cast<std::size_t>(std::max(1, team));
  const std::size_t nc = pairs.size(), nb = (nc + block - 1) / block;
  members = static_cast<int>(m_count);
  disks = n;
  const bool sorted = SortedPairs(pairs);

  // The disks, split where the pairs' i splits the list into equal parts (the second phase's
  // work is its body); by count when there is no pair to go by.
  disk_bound.assign(m_count + 1, n);
  disk_bound[0] = 0;
  for (std::size_t m = 1; m < m_count; ++m) {
    const std::size_t d = (sorted && nc > 0) ? pairs.i[nc * m / m_count] : n * m / m_count;
    disk_bound[m] = std::clamp(d, disk_bound[m - 1], n);
  }

  body.assign(m_count, BlockRange{});
  shared.clear();
  if (!sorted) {
    if (nb > 0) shared.push_back({0, nb});
  } else {
    // c_first[m]: the first pair with i >= disk_bound[m]; cross[m]: the first pair that joins a
    // disk below the boundary to one at or above it (before c_first[m], or c_first[m] if none).
    std::vector<std::size_t> c_first(m_count + 1, nc), cross(m_count + 1, nc);
    c_first[0] = 0;
    for (std::size_t m = 1; m < m_count; ++m) {
      c_first[m] = static_cast<std::size_t>(
          std::lower_bound(pairs.i.begin(), pairs.i.end(), disk_bound[m]) - pairs.i.begin());
      cross[m] = c_first[m];
      for (std::size_t c = 0; c < c_first[m]; ++c) {
        if (pairs.j[c] >= disk_bound[m]) {
          cross[m] = c;
          break;
        }
      }
    }
    // Member m's body: from the block after its first pair's to the block of the next
    // boundary's first crossing pair. The shared blocks around boundary m: [floor(cross[m]),
    // ceil(c_first[m])).
    std::vector<std::size_t> lo(m_count + 1, nb), hi(m_count + 1, 0);
    lo[0] = 0;
    hi[0] = 0;
    for (std::size_t m = 1; m < m_count; ++m) {
      lo[m] = cross[m] / block;
      hi[m] = (c_first[m] + block - 1) / block;
    }
    for (std::size_t m = 0; m < m_count; ++m) {
      if (hi[m] < lo[m + 1]) body[m] = {hi[m], lo[m + 1]};
    }
    for (std::size_t m = 1; m < m_count; ++m) {
      if (lo[m] >= hi[m]) continue;
      if (!shared.empty() && lo[m] <= shared.back().end) {
        shared.back().end = std::max(shared.back().end, hi[m]);
      } else {
        shared.push_back({lo[m], hi[m]});
      }
    }
  }

  shared_blocks.clear();
  slot_count = 0;
  for (const BlockRange& r : shared) {
    for (std::size_t b = r.begin; b < r.end; ++b) {
      shared_blocks.push_back({b, slot_count});
      slot_count += std::min(nc, (b + 1) * block) - b * block;
    }
  }

  // The disk-wall contacts of each member's disks: one run each in a list sorted by disk (wall
  // keys put the disk in the high half), which the member computes; otherwise all of them,
  // filtered, and the last member computes them.
  const std::size_t nw = walls.size();
  const bool walls_sorted = std::is_sorted(walls.i.begin(), walls.i.end());
  wall_range.assign(m_count, {0, nw});
  wall_compute.assign(m_count, {0, 0});
  wall_compute[m_count - 1] = {0, nw};
  if (walls_sorted) {
    const auto at = [&](std::size_t d) {
      return static_cast<std::size_t>(
          std::lower_bound(walls.i.begin(), walls.i.end(), d) - walls.i.begin());
    };
    for (std::size_t m = 0; m < m_count; ++m) {
      wall_range[m] = {at(disk_bound[m]), at(disk_bound[m + 1])};
      wall_compute[m] = wall_range[m];
    }
  }

  // The first phase: each member's wall contacts, and the shared blocks in list order cut so
  // that every member's part costs about the same.
  const double total =
      static_cast<double>(slot_count) + wall_weight * static_cast<double>(nw);
  const double target = total / static_cast<double>(m_count);
  first_bound.assign(m_count + 1, shared_blocks.size());
  first_bound[0] = 0;
  std::size_t q = 0;
  for (std::size_t m = 0; m + 1 < m_count; ++m) {
    double load = wall_weight * static_cast<double>(wall_compute[m].second - wall_compute[m].first);
    while (q < shared_blocks.size()) {
      const std::size_t b = shared_blocks[q].first;
      const double size = static_cast<double>(std::min(nc, (b + 1) * block) - b * block);
      if (load + 0.5 * size > target) break;
      load += size;
      ++q;
    }
    first_bound[m + 1] = q;
  }
  stale = false;
}

std::size_t TeamPlan::Bytes() const {
  return (disk_bound.capacity() + first_bound.capacity()) *
             sizeof(std::size_t) +
         (body.capacity() + shared.capacity()) * sizeof(BlockRange) +
         (shared_blocks.capacity() + wall_range.capacity() + wall_compute.capacity()) *
             sizeof(std::pair<std::size_t, std::size_t>);
}

}  // namespace dem::internal
