// dem/neighbor_search.cc
#include "dem/neighbor_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

// Sorts the candidates by key and copies them into a fresh list (no history yet).
ContactList NeighborSearch::SortedList(std::vector<Candidate>* candidates) {
  std::sort(candidates->begin(), candidates->end(), [](const Candidate& l, const Candidate& r) {
    return l.key < r.key;
  });
  ContactList list;
  list.Resize(candidates->size(), false);
  for (std::size_t c = 0; c < candidates->size(); ++c) {
    list.key[c] = (*candidates)[c].key;
    list.i[c] = (*candidates)[c].i;
    list.j[c] = (*candidates)[c].j;
  }
  return list;
}

std::size_t NeighborSearch::Bytes() const {
  std::size_t b = scratch_.capacity() * sizeof(Candidate);
  for (const auto* v : {&x_ref_, &y_ref_, &s_ref_}) b += v->capacity() * sizeof(double);
  for (const auto* v : {&cell_start_, &cell_items_, &cell_of_}) {
    b += v->capacity() * sizeof(std::uint32_t);
  }
  return b;
}

bool NeighborSearch::NeedsRebuild(const Particles& p, const std::vector<Wall>& walls) const {
  return NeedsRebuild(MaxDisplacement2(p, 0, p.size()), walls);
}

// The largest squared displacement is a maximum, exact in any order: kLanes running maxima (one
// per residue of k) are independent chains the CPU overlaps, where one running maximum was a
// chain of dependent compares (3.5 % of a serial step at N = 4000; 2 % faster step,
// bench/README.md). Each lane keeps the std::max(m, d2) of the one-chain loop (m < d2 ? d2 : m:
// a NaN d2 is passed over the same way), so the result is the same bit for bit.
double NeighborSearch::MaxDisplacement2(const Particles& p,
                                        std::size_t begin,
                                        std::size_t end) const {
  if (x_ref_.size() != p.size()) return std::numeric_limits<double>::infinity();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict xr = x_ref_.data();
  const double* __restrict yr = y_ref_.data();
  constexpr std::size_t kLanes = 8;
  double lane[kLanes] = {};
  std::size_t k = begin;
  for (; k + kLanes <= end; k += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double dx = x[k + l] - xr[k + l], dy = y[k + l] - yr[k + l];
      const double d2 = dx * dx + dy * dy;
      lane[l] = lane[l] < d2 ? d2 : lane[l];
    }
  }
  double max2 = 0.0;
  for (; k < end; ++k) {
    const double dx = x[k] - xr[k], dy = y[k] - yr[k];
    max2 = std::max(max2, dx * dx + dy * dy);
  }
  for (const double m : lane) max2 = std::max(max2, m);
  return max2;
}

bool NeighborSearch::NeedsRebuild(double max_displacement2, const std::vector<Wall>& walls) const {
  if (s_ref_.size() != walls.size() || !(max_displacement2 < std::numeric_limits<double>::infinity())) {
    return true;
  }
  double max_wall = 0.0;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    max_wall = std::max(max_wall, std::abs(walls[w].s - s_ref_[w]));
  }
  const double max_p = std::sqrt(max_displacement2);
  return 2.0 * max_p > skin_ || max_p + max_wall > skin_;
}

namespace {
// The cell of a scaled coordinate u in [0, n): clamped, and 0 for a non-finite u (a cast of NaN
// or of a value beyond the int64 range is undefined).
std::int64_t CellIndex(double u, std::int64_t n) {
  if (!(u >= 0.0)) return 0;  // also NaN
  if (!(u < static_cast<double>(n))) return n - 1;
  return std::min<std::int64_t>(n - 1, static_cast<std::int64_t>(u));
}
}  // namespace

void NeighborSearch::Rebuild(const Particles& p,
                             const std::vector<Wall>& walls,
                             bool with_pair_history,
                             bool with_wall_history,
                             ContactList* pairs,
                             ContactList* wall_contacts) {
  ++rebuild_count_;
  const std::size_t n = p.size();
  x_ref_ = p.x;
  y_ref_ = p.y;
  s_ref_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) s_ref_[w] = walls[w].s;

  // --- pairs: cell grid of side >= 2 R_max + skin, so candidates lie in the 3x3 neighbourhood.
  scratch_.clear();
  if (n > 1) {
    double r_max = 0.0, x0 = p.x[0], x1 = p.x[0], y0 = p.y[0], y1 = p.y[0];
    for (std::size_t k = 0; k < n; ++k) {
      r_max = std::max(r_max, p.radius[k]);
      x0 = std::min(x0, p.x[k]);
      x1 = std::max(x1, p.x[k]);
      y0 = std::min(y0, p.y[k]);
      y1 = std::max(y1, p.y[k]);
    }
    const double cell = 2.0 * r_max + skin_;
    // Cap the grid at ~4 cells per particle so that a few far-flung disks cannot blow it up.
    const double max_cells = 4.0 * static_cast<double>(n) + 16.0;
    double nxd = std::floor((x1 - x0) / cell) + 1.0, nyd = std::floor((y1 - y0) / cell) + 1.0;
    // A state gone non-finite (an overflow: k_n = 1e300) must not size the grid: the cast of a
    // NaN or inf cell count is undefined and indexed far out of the cell array. One cell then
    // holds everything (NaN distances make no contact), and the lab's health check stops the run
    // after the step (Step() never throws).
    if (!(std::isfinite(nxd) && std::isfinite(nyd) && std::isfinite(cell) && cell > 0)) {
      nxd = 1.0;
      nyd = 1.0;
    }
    double cell_x = cell, cell_y = cell;
    if (nxd * nyd > max_cells) {
      const double scale = std::sqrt(nxd * nyd / max_cells);
      nxd = std::max(1.0, std::floor(nxd / scale));
      nyd = std::max(1.0, std::floor(nyd / scale));
      cell_x = std::max(cell, (x1 - x0) / nxd * (1.0 + 1e-12));
      cell_y = std::max(cell, (y1 - y0) / nyd * (1.0 + 1e-12));
      nxd = std::floor((x1 - x0) / cell_x) + 1.0;
      nyd = std::floor((y1 - y0) / cell_y) + 1.0;
    }
    const std::int64_t nx = static_cast<std::int64_t>(nxd), ny = static_cast<std::int64_t>(nyd);
    const std::size_t ncell = static_cast<std::size_t>(nx * ny);
    cell_start_.assign(ncell + 1, 0);
    cell_of_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::int64_t cx = CellIndex((p.x[k] - x0) / cell_x, nx);
      const std::int64_t cy = CellIndex((p.y[k] - y0) / cell_y, ny);
      cell_of_[k] = static_cast<std::uint32_t>(cy * nx + cx);
      ++cell_start_[cell_of_[k] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(n);
    {
      std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t k = 0; k < n; ++k)
        cell_items_[fill[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
    }
    for (std::size_t a = 0; a < n; ++a) {
      const std::int64_t c = cell_of_[a];
      const std::int64_t cx = c % nx, cy = c / nx;
      const double xa = p.x[a], ya = p.y[a], ra = p.radius[a] + skin_;
      for (std::int64_t oy = std::max<std::int64_t>(0, cy - 1); oy <= std::min(ny - 1, cy + 1);
           ++oy) {
        for (std::int64_t ox = std::max<std::int64_t>(0, cx - 1); ox <= std::min(nx - 1, cx + 1);
             ++ox) {
          const std::size_t cc = static_cast<std::size_t>(oy * nx + ox);
          for (std::uint32_t q = cell_start_[cc]; q < cell_start_[cc + 1]; ++q) {
            const std::uint32_t b = cell_items_[q];
            if (b <= a) continue;
            if (p.inv_mass[a] == 0.0 && p.inv_mass[b] == 0.0) continue;  // two fixed disks
            const double dx = xa - p.x[b], dy = ya - p.y[b], reach = ra + p.radius[b];
            if (dx * dx + dy * dy >= reach * reach) continue;
            std::uint32_t i = static_cast<std::uint32_t>(a), j = b;
            if (slot_keys_) {  // i = a < j = b here
              scratch_.push_back({PairKey(i, j), i, j});
              continue;
            }
            if (p.id[i] > p.id[j]) std::swap(i, j);
            scratch_.push_back({PairKey(p.id[i], p.id[j]), i, j});
          }
        }
      }
    }
  }
  {
    ContactList next = SortedList(&scratch_);
    if (with_pair_history) CarryOverHistory(pairs->key, pairs->xi, next.key, &next.xi);
    FillPairConstants(p, &next);
    *pairs = std::move(next);
  }

  // --- walls: every disk against every wall (few walls).
  scratch_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (p.inv_mass[k] == 0.0) continue;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double gap = p.x[k] * walls[w].normal.x + p.y[k] * walls[w].normal.y - walls[w].s;
      if (gap < p.radius[k] + skin_) {
        scratch_.push_back({PairKey(slot_keys_ ? static_cast<std::uint32_t>(k) : p.id[k],
                                    static_cast<std::uint32_t>(w)),
                            static_cast<std::uint32_t>(k),
                            static_cast<std::uint32_t>(w)});
      }
    }
  }
  {
    ContactList next = SortedList(&scratch_);
    if (with_wall_history) {
      CarryOverHistory(wall_contacts->key, wall_contacts->xi, next.key, &next.xi);
    }
    *wall_contacts = std::move(next);
  }
}

}  // namespace dem
