// tests/dem/checkpoint_test.cc
// Determinism (same input => same state hash, bit for bit) and checkpoint/restore: continuing a
// restored run is bit-identical to the uninterrupted run, for both integrators, with friction,
// mobile and prescribed walls, external forces and a neighbour rebuild after the restore.
#include <gtest/gtest.h>

#include <sstream>

#include "dem/input_error.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

using Scene = testing::MovingWallScene;

Scene MakeScene(IntegratorType it) { return testing::MakeMovingWallScene(it, 30, 5); }

void Drive(World* w, int steps) { testing::DriveAtStress(w, steps); }

TEST(Determinism, SameInputSameHashDifferentInputDifferentHash) {
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    Scene sc = MakeScene(it);
    World a(sc.def, sc.s.particles, sc.s.walls), b(sc.def, sc.s.particles, sc.s.walls);
    a.SetExternalForce(4, {0.5, -0.2});
    b.SetExternalForce(4, {0.5, -0.2});
    Drive(&a, 3000);
    Drive(&b, 3000);
    EXPECT_EQ(a.StateHash(), b.StateHash());
    EXPECT_EQ(a.particles().x, b.particles().x);
    // A 1e-12 change of one initial position changes the hash. (One ulp of a velocity may not:
    // v dt is ~1e-5 of x, so the difference can round away before it reaches any position.)
    sc.s.particles[7].position.x *= 1.0 + 1e-12;
    World c(sc.def, sc.s.particles, sc.s.walls);
    c.SetExternalForce(4, {0.5, -0.2});
    Drive(&c, 3000);
    EXPECT_NE(a.StateHash(), c.StateHash());
  }
}

TEST(Checkpoint, RestoreThenContinueIsBitIdenticalToStraightThrough) {
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    Scene sc = MakeScene(it);
    World straight(sc.def, sc.s.particles, sc.s.walls);
    straight.SetExternalForce(4, {0.5, -0.2});
    Drive(&straight, 2000);
    std::stringstream checkpoint;
    straight.Save(checkpoint);
    const std::int64_t rebuilds_at_save = straight.neighbor_rebuilds();
    Drive(&straight, 3000);
    ASSERT_GT(straight.neighbor_rebuilds(), rebuilds_at_save);  // a rebuild after the restore

    World resumed(sc.def, sc.s.particles, sc.s.walls);  // fresh world, same scene
    resumed.Restore(checkpoint);
    EXPECT_EQ(resumed.step_count(), 2000);
    Drive(&resumed, 3000);
    EXPECT_EQ(resumed.StateHash(), straight.StateHash()) << ToString(it);
    EXPECT_EQ(resumed.particles().x, straight.particles().x);
    EXPECT_EQ(resumed.particles().omega, straight.particles().omega);
    EXPECT_EQ(resumed.WallPosition(3), straight.WallPosition(3));
    EXPECT_EQ(resumed.ledger().friction, straight.ledger().friction);
    EXPECT_EQ(resumed.ledger().boundary_work, straight.ledger().boundary_work);
    EXPECT_EQ(resumed.time(), straight.time());
  }
}

TEST(Checkpoint, RefusesAnotherSceneAndTruncatedStreams) {
  Scene sc = MakeScene(IntegratorType::kGear5);
  World w(sc.def, sc.s.particles, sc.s.walls);
  w.Run(10);
  std::stringstream good;
  w.Save(good);
  const std::string bytes = good.str();

  Scene other = sc;
  other.s.particles[0].radius *= 1.01;
  World o(other.def, other.s.particles, other.s.walls);
  std::stringstream in1(bytes);
  EXPECT_THROW(o.Restore(in1), InputError);

  WorldDef verlet = sc.def;
  verlet.integrator = IntegratorType::kVelocityVerlet;
  World v(verlet, sc.s.particles, sc.s.walls);
  std::stringstream in2(bytes);
  EXPECT_THROW(v.Restore(in2), InputError);

  World t(sc.def, sc.s.particles, sc.s.walls);
  std::stringstream in3(bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(t.Restore(in3), InputError);
  std::stringstream in4("not a checkpoint at all");
  EXPECT_THROW(t.Restore(in4), InputError);
}

}  // namespace
}  // namespace dem
