// dem/contact_list.cc
#include "dem/contact_list.h"

#include "dem/particles.h"

namespace dem {

void ContactList::Resize(std::size_t n, bool with_history) {
  key.resize(n);
  i.resize(n);
  j.resize(n);
  xi.assign(with_history ? n : 0, 0.0);
  normal_force.assign(n, 0.0);
  tangential_force.assign(n, 0.0);
  sliding.assign(n, 0);
}

void FillPairConstants(const Particles& p, ContactList* pairs) {
  const std::size_t n = pairs->size();
  pairs->reduced_mass.resize(n);
  pairs->inv_contact_length.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const std::uint32_t i = pairs->i[c], j = pairs->j[c];
    pairs->reduced_mass[c] = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
    pairs->inv_contact_length[c] = 1.0 / (p.radius[i] + p.radius[j]);
  }
}

void CarryOverHistory(const std::vector<std::uint64_t>& previous_keys,
                      const std::vector<double>& previous_xi,
                      const std::vector<std::uint64_t>& next_keys,
                      std::vector<double>* next_xi) {
  next_xi->assign(next_keys.size(), 0.0);
  std::size_t old = 0;
  const std::size_t n_old = previous_keys.size();
  for (std::size_t c = 0; c < next_keys.size(); ++c) {
    while (old < n_old && previous_keys[old] < next_keys[c]) ++old;
    if (old < n_old && previous_keys[old] == next_keys[c]) (*next_xi)[c] = previous_xi[old];
  }
}

}  // namespace dem
