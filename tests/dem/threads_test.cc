// tests/dem/threads_test.cc
// Threads inside one run (WorldDef::threads, issue 14): the state after N steps is bit-identical
// for 1, 2 and 3 threads, with friction (pairs and walls), damping, a mobile and a prescribed
// wall, body forces and neighbour rebuilds; switching the thread count mid-run and restoring a
// checkpoint into a threaded world change nothing either.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "dem/input_error.h"
#include "dem/team_plan.h"
#include "dem/thread_team.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

using Scene = testing::MovingWallScene;

// > 512 disks and > 512 pair candidates, so that the disk and contact blocks of world.cc are
// several and the members' shares differ between 2 and 3 threads; radii grown so that most
// lattice neighbours overlap and push each other (contacts open, close and slide).
Scene MakeScene(IntegratorType it, NormalLaw law, bool body_forces) {
  Scene sc = testing::MakeMovingWallScene(it, 700, 11, 1.15);
  sc.def.contact.normal_law = law;
  if (body_forces) {
    sc.def.gravity = {0.05, -0.2};
    sc.def.global_damping = 0.3;
  }
  return sc;
}

void Drive(World* w, int steps) { testing::DriveAtStress(w, steps); }

struct Outcome {
  std::uint64_t hash;
  std::int64_t rebuilds;
  std::size_t touching, candidates;
};

Outcome RunWith(const Scene& sc, int threads, int steps) {
  WorldDef def = sc.def;
  def.threads = threads;
  World w(def, sc.s.particles, sc.s.walls);
  EXPECT_EQ(w.threads(), threads);
  w.SetExternalForce(7, {0.5, -0.2});
  Drive(&w, steps);
  return {w.StateHash(), w.neighbor_rebuilds(), w.Contacts().size(), w.pair_candidates().size()};
}

TEST(Threads, StateHashIsTheSameForOneTwoAndThreeThreads) {
  struct Case {
    IntegratorType it;
    NormalLaw law;
    bool body;
  };
  for (const Case& c : {Case{IntegratorType::kGear5, NormalLaw::kOverlapArea, false},
                        Case{IntegratorType::kGear5, NormalLaw::kHooke, true},
                        Case{IntegratorType::kVelocityVerlet, NormalLaw::kOverlapArea, true},
                        Case{IntegratorType::kVelocityVerlet, NormalLaw::kHooke, false}}) {
    const Scene sc = MakeScene(c.it, c.law, c.body);
    const Outcome one = RunWith(sc, 1, 800);
    // The scene exercises what the threaded step reorganises.
    EXPECT_GE(one.rebuilds, 3) << "too few neighbour rebuilds to test them";
    EXPECT_GT(one.touching, 100u);
    EXPECT_GT(one.candidates, 1024u);  // several contact blocks
    for (int threads : {2, 3}) {
      const Outcome many = RunWith(sc, threads, 800);
      EXPECT_EQ(many.hash, one.hash) << ToString(c.it) << " " << ToString(c.law)
                                     << (c.body ? " with body forces" : "") << ": " << threads
                                     << " threads";
      EXPECT_EQ(many.rebuilds, one.rebuilds);
    }
  }
}

// At 4000 disks each member has a body of contacts of its own disks, which it adds up at once,
// beside the shared blocks (team_plan.h); the 700-disk scene above has few blocks, all shared.
TEST(Threads, ALargeSceneWithBodiesIsTheSameForOneTwoAndThreeThreads) {
  for (const bool body : {false, true}) {
    const IntegratorType it = body ? IntegratorType::kVelocityVerlet : IntegratorType::kGear5;
    Scene sc = testing::MakeMovingWallScene(it, 4000, 5, 1.15);
    if (body) {
      sc.def.gravity = {0.05, -0.2};
      sc.def.global_damping = 0.3;
    }
    const Outcome one = RunWith(sc, 1, 200);
    World probe(sc.def, sc.s.particles, sc.s.walls);
    for (int threads : {2, 3}) {
      internal::TeamPlan plan;
      plan.Build(probe.pair_candidates(), probe.wall_candidates(), 4000, threads, 512, 2.5);
      for (const internal::BlockRange& r : plan.body) EXPECT_FALSE(r.empty()) << threads;
      const Outcome many = RunWith(sc, threads, 200);
      EXPECT_EQ(many.hash, one.hash) << (body ? "Verlet with body forces" : "Gear-5") << ", "
                                     << threads << " threads";
    }
  }
}

TEST(Threads, ChangingTheThreadCountMidRunAndRestoringChangeNothing) {
  const Scene sc = MakeScene(IntegratorType::kGear5, NormalLaw::kOverlapArea, false);
  World straight(sc.def, sc.s.particles, sc.s.walls);
  Drive(&straight, 900);

  World switched(sc.def, sc.s.particles, sc.s.walls);
  Drive(&switched, 300);
  switched.SetThreads(3);
  Drive(&switched, 300);
  std::stringstream ckpt;
  switched.Save(ckpt);
  switched.SetThreads(2);
  Drive(&switched, 300);
  EXPECT_EQ(switched.StateHash(), straight.StateHash());

  WorldDef def = sc.def;
  def.threads = 2;
  World restored(def, sc.s.particles, sc.s.walls);
  restored.Restore(ckpt);
  Drive(&restored, 300);
  EXPECT_EQ(restored.StateHash(), straight.StateHash());
}

TEST(Threads, ZeroThreadsIsRefused) {
  const Scene sc = MakeScene(IntegratorType::kGear5, NormalLaw::kHooke, false);
  WorldDef def = sc.def;
  def.threads = 0;
  EXPECT_THROW(World(def, sc.s.particles, sc.s.walls), InputError);
}

TEST(ThreadTeam, EveryMemberRunsOnceAndTheSharesTileTheRange) {
  for (int size : {1, 2, 3, 5}) {
    ThreadTeam team(size);
    ASSERT_EQ(team.size(), size);
    for (int round = 0; round < 50; ++round) {  // many jobs in a row: no member skips one
      std::vector<int> calls(static_cast<std::size_t>(size), 0);
      auto job = [&](int t) { ++calls[static_cast<std::size_t>(t)]; };
      team.Run(job);
      for (int c : calls) ASSERT_EQ(c, 1);
    }
    for (std::size_t n : {0u, 1u, 7u, 1000u}) {
      std::size_t next = 0;
      for (int t = 0; t < size; ++t) {
        const auto [b, e] = ThreadTeam::Share(n, t, size);
        EXPECT_EQ(b, next);
        EXPECT_LE(e - b, n / static_cast<std::size_t>(size) + 1);
        next = e;
      }
      EXPECT_EQ(next, n);
    }
  }
}

}  // namespace
}  // namespace dem
