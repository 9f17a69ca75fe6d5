// tests/dem/spatial_sort_test.cc
// WorldDef::spatial_sort (issue 14; dem/spatial_sort.h): the disks' storage re-sorted in cell
// order at every neighbour-list rebuild. A sorted run is bit-identical for 1, 2 and 3 threads;
// every slot keeps its disk's identity and constants; it follows the unsorted run (the same
// physics, summed in another order: equal to rounding over a short run), tangential springs
// included (they survive the relabelling); the storage is in cell order after each rebuild; a
// world without the option never moves a slot; a sorted world refuses a checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "dem/input_error.h"
#include "dem/spatial_sort.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

struct Scene {
  WorldDef def;
  testing::PackingScene s;
};

// A lattice packing of > 512 disks stored in a random order (as after random insertion), radii
// grown so that most neighbours overlap; friction on pairs and walls, a mobile top wall.
Scene ShuffledScene(IntegratorType it, NormalLaw law) {
  Scene sc{testing::FrictionalDef(it, 2e-4), testing::MakeLatticePacking(700, 11, 0.5)};
  for (ParticleDef& p : sc.s.particles) p.radius *= 1.15;
  testing::Rng rng(29);
  std::vector<ParticleDef>& p = sc.s.particles;
  for (std::size_t k = p.size(); k > 1; --k) std::swap(p[k - 1], p[rng.Next() % k]);
  sc.def.contact.normal_law = law;
  sc.def.contact.wall_friction_coefficient = 0.3;
  sc.def.spatial_sort = true;
  testing::MobileTopPrescribedRight(&sc.s);
  return sc;
}

void Drive(World* w, int steps) { testing::DriveAtStress(w, steps); }

// The scene's world with its disks re-sorted and the same world without, each driven 600 steps.
struct SortedAndPlain {
  explicit SortedAndPlain(const Scene& sc) {
    WorldDef plain_def = sc.def;
    plain_def.spatial_sort = false;
    sorted = std::make_unique<World>(sc.def, sc.s.particles, sc.s.walls);
    plain = std::make_unique<World>(plain_def, sc.s.particles, sc.s.walls);
    Drive(sorted.get(), 600);
    Drive(plain.get(), 600);
  }
  std::unique_ptr<World> sorted, plain;
};

double CellSide(const World& w) {
  const std::vector<double>& r = w.particles().radius;
  return 2.0 * *std::max_element(r.begin(), r.end()) + w.def().skin;
}

TEST(SpatialSort, IsBitIdenticalForOneTwoAndThreeThreads) {
  for (const auto& [it, law] : {std::pair{IntegratorType::kGear5, NormalLaw::kOverlapArea},
                                std::pair{IntegratorType::kVelocityVerlet, NormalLaw::kHooke}}) {
    const Scene sc = ShuffledScene(it, law);
    World one(sc.def, sc.s.particles, sc.s.walls);
    Drive(&one, 800);
    EXPECT_GE(one.neighbor_rebuilds(), 3) << "too few rebuilds to test the re-sorting";
    for (int threads : {2, 3}) {
      WorldDef def = sc.def;
      def.threads = threads;
      World many(def, sc.s.particles, sc.s.walls);
      Drive(&many, 800);
      EXPECT_EQ(many.StateHash(), one.StateHash()) << ToString(it) << ", " << threads << " threads";
    }
  }
}

TEST(SpatialSort, KeepsEachDisksIdentityAndFollowsTheUnsortedRun) {
  const Scene sc = ShuffledScene(IntegratorType::kGear5, NormalLaw::kOverlapArea);
  SortedAndPlain runs(sc);
  World& sorted = *runs.sorted;
  World& plain = *runs.plain;
  ASSERT_EQ(sorted.neighbor_rebuilds(), plain.neighbor_rebuilds());
  const Particles& s = sorted.particles();
  const Particles& u = plain.particles();
  std::size_t moved = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::uint32_t id = s.id[k];
    ASSERT_LT(id, u.size());
    EXPECT_EQ(u.id[id], id) << "an unsorted world keeps slot = id";
    moved += id != k ? 1 : 0;
    // The constants travel with the disk, exactly.
    EXPECT_EQ(s.radius[k], sc.s.particles[id].radius);
    EXPECT_EQ(s.mass[k], u.mass[id]);
    EXPECT_EQ(s.inv_inertia[k], u.inv_inertia[id]);
    // The motion is the same to rounding (contact sums in another order).
    EXPECT_NEAR(s.x[k], u.x[id], 1e-10);
    EXPECT_NEAR(s.y[k], u.y[id], 1e-10);
    EXPECT_NEAR(s.omega[k], u.omega[id], 1e-7 * (1.0 + std::abs(u.omega[id])));
  }
  EXPECT_GT(moved, s.size() / 2) << "the shuffled storage was not re-sorted";
  EXPECT_NEAR(sorted.WallPosition(3), plain.WallPosition(3), 1e-10);
  // Every touching contact, with its spring, is found under the same pair of ids.
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> springs;
  std::size_t sticking = 0;
  for (const ContactInfo& c : plain.Contacts()) {
    if (!c.with_wall) springs[{std::min(c.id_i, c.id_j), std::max(c.id_i, c.id_j)}] =
        c.tangential_displacement;
  }
  std::size_t pairs = 0;
  for (const ContactInfo& c : sorted.Contacts()) {
    if (c.with_wall) continue;
    ++pairs;
    const auto it = springs.find({std::min(c.id_i, c.id_j), std::max(c.id_i, c.id_j)});
    ASSERT_NE(it, springs.end()) << "contact " << c.id_i << "-" << c.id_j << " only when sorted";
    EXPECT_NEAR(c.tangential_displacement, it->second, 1e-12);
    sticking += it->second != 0.0 ? 1 : 0;
  }
  EXPECT_EQ(pairs, springs.size());
  EXPECT_GT(sticking, 100u) << "too few loaded springs to test their carry-over";
}

// Rolling resistance (rolling_law.h): theta_r = phi_i - phi_j changes sign when re-labelling
// swaps a pair's i and j (RelabelContacts); a sign lost there would turn the rolling torque of
// every such contact around at the next step and the sorted run would leave the unsorted one.
TEST(SpatialSort, CarriesTheRollingSpringsWithTheirSign) {
  Scene sc = ShuffledScene(IntegratorType::kGear5, NormalLaw::kOverlapArea);
  sc.def.contact.rolling_friction = 0.5;
  SortedAndPlain runs(sc);
  World& sorted = *runs.sorted;
  World& plain = *runs.plain;
  ASSERT_GE(sorted.neighbor_rebuilds(), 3) << "too few rebuilds to test the re-sorting";
  ASSERT_EQ(sorted.neighbor_rebuilds(), plain.neighbor_rebuilds());
  const Particles& s = sorted.particles();
  const Particles& u = plain.particles();
  double omega_scale = 0.0;
  for (double w : u.omega) omega_scale = std::max(omega_scale, std::abs(w));
  ASSERT_GT(omega_scale, 0.0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::uint32_t id = s.id[k];
    EXPECT_NEAR(s.x[k], u.x[id], 1e-10);
    EXPECT_NEAR(s.y[k], u.y[id], 1e-10);
    EXPECT_NEAR(s.omega[k], u.omega[id], 1e-7 * omega_scale) << "disk " << id;
  }
}

TEST(SpatialSort, StorageIsInCellOrderAfterEachRebuild) {
  const Scene sc = ShuffledScene(IntegratorType::kVelocityVerlet, NormalLaw::kHooke);
  World w(sc.def, sc.s.particles, sc.s.walls);
  EXPECT_TRUE(internal::CellOrder(w.particles(), CellSide(w)).empty()) << "after construction";
  std::int64_t rebuilds = w.neighbor_rebuilds();
  int checked = 0;
  for (int k = 0; k < 800; ++k) {
    Drive(&w, 1);
    if (w.neighbor_rebuilds() == rebuilds) continue;
    rebuilds = w.neighbor_rebuilds();
    // Sorted at the rebuild's positions; Verlet's corrector moves only velocities, so these are
    // the positions now.
    EXPECT_TRUE(internal::CellOrder(w.particles(), CellSide(w)).empty()) << "step " << k;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(SpatialSort, CellOrderIsRowByRowAndEmptyWhenSorted) {
  Particles p;
  p.Resize(4);
  // Cells of side 1: (1, 1), (0, 0), (0, 1), (1, 0) -> rows y = 0 then y = 1, x ascending.
  const double xs[] = {1.5, 0.5, 0.5, 1.5}, ys[] = {1.5, 0.5, 1.5, 0.5};
  for (std::uint32_t k = 0; k < 4; ++k) {
    p.id[k] = k;
    p.x[k] = xs[k];
    p.y[k] = ys[k];
  }
  const std::vector<std::uint32_t> order = internal::CellOrder(p, 1.0);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 3, 2, 0}));
  internal::PermuteParticles(order, &p);
  EXPECT_EQ(p.id, (std::vector<std::uint32_t>{1, 3, 2, 0}));
  EXPECT_TRUE(internal::CellOrder(p, 1.0).empty());
  // Two disks of one cell go by id.
  p.x[0] = p.x[1] = 0.2;
  p.y[0] = p.y[1] = 0.2;
  p.id[0] = 7;
  p.id[1] = 3;
  const std::vector<std::uint32_t> tie = internal::CellOrder(p, 1.0);
  ASSERT_FALSE(tie.empty());
  EXPECT_EQ(tie[0], 1u);
  EXPECT_EQ(tie[1], 0u);
}

TEST(SpatialSort, WithoutItNoSlotMoves) {
  Scene sc = ShuffledScene(IntegratorType::kGear5, NormalLaw::kHooke);
  sc.def.spatial_sort = false;
  World w(sc.def, sc.s.particles, sc.s.walls);
  Drive(&w, 300);
  for (std::size_t k = 0; k < w.num_particles(); ++k) ASSERT_EQ(w.particles().id[k], k);
}

TEST(SpatialSort, ASortedWorldRefusesACheckpoint) {
  const Scene sc = ShuffledScene(IntegratorType::kGear5, NormalLaw::kHooke);
  World w(sc.def, sc.s.particles, sc.s.walls);
  std::stringstream out;
  EXPECT_THROW(w.Save(out), InputError);
  WorldDef plain = sc.def;
  plain.spatial_sort = false;
  World u(plain, sc.s.particles, sc.s.walls);
  u.Save(out);
  EXPECT_THROW(w.Restore(out), InputError);
}

}  // namespace
}  // namespace dem
