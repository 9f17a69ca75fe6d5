// dem/spatial_sort.cc
#include "dem/spatial_sort.h"

#include <algorithm>
#include <cmath>

namespace dem::internal {

namespace {
// The cell of a scaled coordinate u >= 0, clamped to 32 bits (0 for NaN).
std::uint32_t Cell(double u) {
  if (!(u >= 0.0)) return 0;
  if (!(u < 4294967295.0)) return 0xFFFFFFFFu;
  return static_cast<std::uint32_t>(u);
}
}  // namespace

std::vector<std::uint32_t> CellOrder(const Particles& p, double cell) {
  const std::size_t n = p.size();
  if (n < 2 || !(cell > 0.0) || !std::isfinite(cell)) return {};
  double x0 = p.x[0], y0 = p.y[0];
  for (std::size_t k = 0; k < n; ++k) {
    x0 = std::min(x0, p.x[k]);
    y0 = std::min(y0, p.y[k]);
  }
  if (!(std::isfinite(x0) && std::isfinite(y0))) return {};
  struct Item {
    std::uint64_t code;
    std::uint32_t id, slot;
  };
  std::vector<Item> items(n);
  const double inv = 1.0 / cell;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t cx = Cell((p.x[k] - x0) * inv), cy = Cell((p.y[k] - y0) * inv);
    const std::uint64_t code = (std::uint64_t{cy} << 32) | cx;  // row by row, left to right
    items[k] = {code, p.id[k], static_cast<std::uint32_t>(k)};
  }
  const auto less = [](const Item& a, const Item& b) {
    return a.code != b.code ? a.code < b.code : a.id < b.id;
  };
  if (std::is_sorted(items.begin(), items.end(), less)) return {};
  std::sort(items.begin(), items.end(), less);
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = items[k].slot;
  return order;
}

void PermuteParticles(const std::vector<std::uint32_t>& order, Particles* p) {
  Permute(order, &p->id);
  for (auto* v : {&p->x, &p->y, &p->angle, &p->vx, &p->vy, &p->omega, &p->fx, &p->fy, &p->torque,
                  &p->radius, &p->inv_radius, &p->mass, &p->inv_mass, &p->inv_inertia, &p->ext_fx,
                  &p->ext_fy}) {
    Permute(order, v);
  }
}

void RelabelContacts(const std::vector<std::uint32_t>& new_of_old, bool pairs, ContactList* cl) {
  const std::size_t nc = cl->size();
  const bool history = !cl->xi.empty();
  const bool rolling = !cl->rolling.empty();  // rolling_law.h
  struct Entry {
    std::uint64_t key;
    std::uint32_t i, j;
    double xi, theta;
  };
  std::vector<Entry> e(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    std::uint32_t i = new_of_old[cl->i[c]], j = pairs ? new_of_old[cl->j[c]] : cl->j[c];
    double theta = rolling ? cl->rolling[c] : 0.0;
    // The tangential spring is symmetric in i and j (du = (u_i - u_j).t with t turning with n,
    // which points from j to i); the rolling rotation theta_r = phi_i - phi_j is not.
    if (pairs && i > j) {
      std::swap(i, j);
      theta = -theta;
    }
    e[c] = {PairKey(i, j), i, j, history ? cl->xi[c] : 0.0, theta};
  }
  std::sort(e.begin(), e.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
  for (std::size_t c = 0; c < nc; ++c) {
    cl->key[c] = e[c].key;
    cl->i[c] = e[c].i;
    cl->j[c] = e[c].j;
    if (history) cl->xi[c] = e[c].xi;
    if (rolling) cl->rolling[c] = e[c].theta;
  }
}

}  // namespace dem::internal
