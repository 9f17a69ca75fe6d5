// tests/dem/team_plan_test.cc
// The plan of a threaded step (dem/team_plan.h): every contact block is computed once, either in
// a member's body (which must hold only that member's disks, so that the member may add its
// forces at once) or in a shared range; the shared blocks are handed out once in the first phase;
// the disks and the wall contacts are split into contiguous runs covering them all. On a sorted
// lattice of 4000 disks most contacts are in bodies; an unsorted list is planned as one shared
// range, and an empty one splits the disks by count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "dem/team_plan.h"

namespace dem::internal {
namespace {

constexpr std::size_t kBlock = 512;

// The pairs (i < j) of an nx-wide lattice of n disks that touch their right, upper and two
// diagonal neighbours, sorted by (i, j) as the neighbour search lists them.
ContactList Lattice(std::size_t n, std::size_t nx) {
  ContactList l;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t x = k % nx;
    std::vector<std::size_t> js;
    if (x + 1 < nx && k + 1 < n) js.push_back(k + 1);
    if (x > 0 && k + nx - 1 < n) js.push_back(k + nx - 1);
    if (k + nx < n) js.push_back(k + nx);
    if (x + 1 < nx && k + nx + 1 < n) js.push_back(k + nx + 1);
    for (std::size_t j : js) {
      l.key.push_back(PairKey(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(j)));
      l.i.push_back(static_cast<std::uint32_t>(k));
      l.j.push_back(static_cast<std::uint32_t>(j));
    }
  }
  return l;
}

// Disk-wall candidates of the lattice's bottom row (wall 2) and left column (wall 0), sorted by
// disk.
ContactList Walls(std::size_t n, std::size_t nx) {
  ContactList l;
  for (std::size_t k = 0; k < n; ++k) {
    const bool left = k % nx == 0, bottom = k < nx;
    for (std::uint32_t w : {0u, 2u}) {
      if ((w == 0 && left) || (w == 2 && bottom)) {
        l.key.push_back(PairKey(static_cast<std::uint32_t>(k), w));
        l.i.push_back(static_cast<std::uint32_t>(k));
        l.j.push_back(w);
      }
    }
  }
  return l;
}

std::size_t Contacts(std::size_t nc, std::size_t b) { return std::min(nc, (b + 1) * kBlock) - b * kBlock; }

// The invariants every plan must keep; returns the contacts in bodies.
std::size_t CheckPlan(const TeamPlan& plan, const ContactList& pairs, const ContactList& walls,
                      std::size_t n, int members) {
  const std::size_t nc = pairs.size(), nb = (nc + kBlock - 1) / kBlock;
  const std::size_t m_count = static_cast<std::size_t>(members);
  EXPECT_TRUE(plan.Fits(n, members));
  EXPECT_EQ(plan.disk_bound.size(), m_count + 1);
  EXPECT_EQ(plan.disk_bound.front(), 0u);
  EXPECT_EQ(plan.disk_bound.back(), n);
  EXPECT_TRUE(std::is_sorted(plan.disk_bound.begin(), plan.disk_bound.end()));

  // Every block once: in one body or in one shared range.
  std::vector<int> seen(nb, 0);
  std::size_t in_bodies = 0;
  for (std::size_t m = 0; m < m_count; ++m) {
    const BlockRange r = plan.body[m];
    for (std::size_t b = r.begin; b < r.end; ++b) {
      ++seen[b];
      in_bodies += Contacts(nc, b);
      for (std::size_t c = b * kBlock; c < std::min(nc, (b + 1) * kBlock); ++c) {
        EXPECT_GE(pairs.i[c], plan.disk_bound[m]) << "contact " << c << " in member " << m;
        EXPECT_LT(pairs.j[c], plan.disk_bound[m + 1]) << "contact " << c << " in member " << m;
      }
    }
  }
  std::size_t shared_contacts = 0;
  for (std::size_t r = 0; r < plan.shared.size(); ++r) {
    EXPECT_LT(plan.shared[r].begin, plan.shared[r].end);
    if (r > 0) {
      EXPECT_GT(plan.shared[r].begin, plan.shared[r - 1].end);  // disjoint, apart
    }
    for (std::size_t b = plan.shared[r].begin; b < plan.shared[r].end; ++b) {
      ++seen[b];
      shared_contacts += Contacts(nc, b);
    }
  }
  for (std::size_t b = 0; b < nb; ++b) EXPECT_EQ(seen[b], 1) << "block " << b;
  EXPECT_EQ(plan.slot_count, shared_contacts);

  // The first phase computes every shared block once, each into its own slots.
  EXPECT_EQ(plan.first_bound.front(), 0u);
  EXPECT_EQ(plan.first_bound.back(), plan.shared_blocks.size());
  EXPECT_TRUE(std::is_sorted(plan.first_bound.begin(), plan.first_bound.end()));
  std::size_t slot = 0;
  std::vector<int> computed(nb, 0);
  for (const auto& [b, s] : plan.shared_blocks) {
    ++computed[b];
    EXPECT_EQ(s, slot);
    slot += Contacts(nc, b);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    bool shared = false;
    for (const BlockRange& r : plan.shared) shared |= b >= r.begin && b < r.end;
    EXPECT_EQ(computed[b], shared ? 1 : 0) << "block " << b;
  }

  // Every wall contact is computed once; each member's wall range holds every wall contact of
  // its disks.
  std::vector<int> wall_computed(walls.size(), 0);
  for (std::size_t m = 0; m < m_count; ++m) {
    for (std::size_t c = plan.wall_compute[m].first; c < plan.wall_compute[m].second; ++c) {
      ++wall_computed[c];
    }
  }
  for (std::size_t c = 0; c < walls.size(); ++c) EXPECT_EQ(wall_computed[c], 1) << "wall " << c;
  for (std::size_t m = 0; m < m_count; ++m) {
    const auto [w0, w1] = plan.wall_range[m];
    for (std::size_t c = 0; c < walls.size(); ++c) {
      const bool ours = walls.i[c] >= plan.disk_bound[m] && walls.i[c] < plan.disk_bound[m + 1];
      if (ours) {
        EXPECT_TRUE(c >= w0 && c < w1) << "wall contact " << c << ", member " << m;
      }
    }
  }
  return in_bodies;
}

TEST(TeamPlan, ASortedLatticeIsMostlyBodies) {
  const std::size_t n = 4000, nx = 63;
  const ContactList pairs = Lattice(n, nx), walls = Walls(n, nx);
  ASSERT_GT(pairs.size(), 20 * kBlock);
  for (int members : {1, 2, 3, 5}) {
    TeamPlan plan;
    plan.Build(pairs, walls, n, members, kBlock, 2.5);
    const std::size_t in_bodies = CheckPlan(plan, pairs, walls, n, members);
    for (int m = 0; m < members; ++m) {
      EXPECT_FALSE(plan.body[static_cast<std::size_t>(m)].empty()) << members << " members";
    }
    // Each boundary shares about two blocks (one row of crossing pairs, rounded out to blocks).
    EXPECT_LE(pairs.size() - in_bodies, static_cast<std::size_t>(members - 1) * 3 * kBlock)
        << members << " members";
    if (members == 1) {
      EXPECT_EQ(in_bodies, pairs.size());
    }
    // Balanced: no body more than its share by a block and a row.
    for (int m = 0; m < members; ++m) {
      const BlockRange r = plan.body[static_cast<std::size_t>(m)];
      EXPECT_LE((r.end - r.begin) * kBlock, pairs.size() / static_cast<std::size_t>(members) + kBlock);
    }
  }
}

TEST(TeamPlan, SmallListsMergeTheirSharedBlocks) {
  // 700 disks, 5 blocks: the boundaries' shared blocks meet.
  const std::size_t n = 700, nx = 26;
  const ContactList pairs = Lattice(n, nx), walls = Walls(n, nx);
  for (int members : {2, 3, 4, 8}) {
    TeamPlan plan;
    plan.Build(pairs, walls, n, members, kBlock, 2.5);
    CheckPlan(plan, pairs, walls, n, members);
  }
}

TEST(TeamPlan, AnUnsortedListIsOneSharedRange) {
  const std::size_t n = 1500, nx = 40;
  ContactList pairs = Lattice(n, nx);
  const ContactList walls = Walls(n, nx);
  std::mt19937 rng(3);
  std::shuffle(pairs.i.begin(), pairs.i.end(), rng);  // no longer sorted, nor i < j throughout
  ContactList unsorted_walls = walls;
  std::reverse(unsorted_walls.i.begin(), unsorted_walls.i.end());
  for (int members : {2, 3}) {  // the last member computes every wall contact; all filter
    TeamPlan plan;
    plan.Build(pairs, unsorted_walls, n, members, kBlock, 2.5);
    CheckPlan(plan, pairs, unsorted_walls, n, members);
    EXPECT_EQ(plan.wall_compute.back().second, unsorted_walls.size());
  }
  for (int members : {2, 3}) {
    TeamPlan plan;
    plan.Build(pairs, walls, n, members, kBlock, 2.5);
    EXPECT_EQ(CheckPlan(plan, pairs, walls, n, members), 0u);
    ASSERT_EQ(plan.shared.size(), 1u);
    EXPECT_EQ(plan.shared[0].begin, 0u);
    EXPECT_EQ(plan.shared[0].end, (pairs.size() + kBlock - 1) / kBlock);
  }
}

TEST(TeamPlan, NoContactsSplitsTheDisksByCount) {
  TeamPlan plan;
  plan.Build(ContactList{}, ContactList{}, 10, 3, kBlock, 2.5);
  EXPECT_EQ(plan.disk_bound, (std::vector<std::size_t>{0, 3, 6, 10}));
  EXPECT_TRUE(plan.shared.empty());
  EXPECT_EQ(plan.slot_count, 0u);
  CheckPlan(plan, ContactList{}, ContactList{}, 10, 3);
  EXPECT_FALSE(plan.Fits(11, 3));
  EXPECT_FALSE(plan.Fits(10, 2));
}

}  // namespace
}  // namespace dem::internal
