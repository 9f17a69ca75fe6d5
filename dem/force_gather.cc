// dem/force_gather.cc
#include "dem/force_gather.h"

namespace dem::internal {

namespace {
// [begin, end) of the contacts of each slot in a list where they form one block per slot (a
// list sorted by key with the slot's id in the high half); empty ranges elsewhere.
void Blocks(const std::vector<std::uint32_t>& owner,
            std::size_t n,
            std::vector<std::uint32_t>* begin,
            std::vector<std::uint32_t>* end) {
  begin->assign(n, 0);
  end->assign(n, 0);
  for (std::size_t c = 0; c < owner.size(); ++c) {
    const std::uint32_t k = owner[c];
    if ((*end)[k] == 0) (*begin)[k] = static_cast<std::uint32_t>(c);
    (*end)[k] = static_cast<std::uint32_t>(c + 1);
  }
}
}  // namespace

void ForceGather::Build(const ContactList& pairs,
                        const ContactList& walls,
                        std::size_t n,
                        ForceSlots* slots) {
  const std::size_t nc = pairs.size();
  j_start.assign(n + 1, 0);
  for (std::size_t c = 0; c < nc; ++c) ++j_start[pairs.j[c] + 1];
  for (std::size_t k = 0; k < n; ++k) j_start[k + 1] += j_start[k];
  j_items.resize(nc);
  {
    std::vector<std::uint32_t> fill(j_start.begin(), j_start.end() - 1);
    for (std::size_t c = 0; c < nc; ++c) j_items[fill[pairs.j[c]]++] = static_cast<std::uint32_t>(c);
  }
  Blocks(pairs.i, n, &i_begin, &i_end);
  Blocks(walls.i, n, &w_begin, &w_end);
  slots->pair.assign(nc, PairSlot{0.0, 0.0, 0.0, 0.0});
  slots->wall.assign(walls.size(), WallSlot{0.0, 0.0, 0.0});
  stale = false;
}

std::size_t ForceGather::Bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&j_start, &j_items, &i_begin, &i_end, &w_begin, &w_end}) {
    b += v->capacity() * sizeof(std::uint32_t);
  }
  return b;
}

}  // namespace dem::internal
