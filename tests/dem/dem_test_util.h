// tests/dem/dem_test_util.h
// Shared helpers for the engine tests: relative-error checks that say what failed, a tiny
// portable RNG (std distributions are not specified bit for bit across libraries), and small
// scenes used by several tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/world.h"

namespace dem::testing {

inline void ExpectRelativeError(double expected,
                                double actual,
                                double tol,
                                const std::string& what) {
  const double scale = std::max(std::abs(expected), 1e-300);
  EXPECT_LE(std::abs(actual - expected) / scale, tol)
      << what << ": expected " << expected << ", got " << actual;
}

// SplitMix64: portable and fully specified.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  double Uniform(double a, double b) { return a + (b - a) * Uniform(); }

 private:
  std::uint64_t s_;
};

// n disks with radii uniform in [0.35, 0.47] on a jittered square lattice of spacing 1.0 (so they
// start slightly apart or barely touching), random velocities of order v0 and spins, inside a
// box of four walls hugging the lattice. Lattice side = ceil(sqrt(n)).
struct PackingScene {
  std::vector<ParticleDef> particles;
  std::vector<WallDef> walls;
  double width = 0, height = 0;
};
inline PackingScene MakeLatticePacking(int n,
                                       std::uint64_t seed,
                                       double v0 = 0.1,
                                       double spacing = 1.0) {
  PackingScene s;
  Rng rng(seed);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (int k = 0; k < n; ++k) {
    ParticleDef p;
    p.radius = rng.Uniform(0.35, 0.47) * spacing;
    p.position = {spacing * (0.5 + k % side) + rng.Uniform(-0.02, 0.02) * spacing,
                  spacing * (0.5 + k / side) + rng.Uniform(-0.02, 0.02) * spacing};
    p.velocity = {rng.Uniform(-v0, v0), rng.Uniform(-v0, v0)};
    p.angular_velocity = rng.Uniform(-v0, v0);
    s.particles.push_back(p);
  }
  s.width = spacing * side;
  s.height = spacing * ((n + side - 1) / side);
  s.walls = BoxWalls(0, s.width, 0, s.height);
  return s;
}

// Frictional, damped, overlap-area model with unit-ish parameters (mean disk mass ~ 0.8).
inline WorldDef FrictionalDef(IntegratorType integrator, double dt) {
  WorldDef def;
  def.integrator = integrator;
  def.time_step = dt;
  def.skin = 0.1;
  def.density = 1.0;
  def.contact.normal_law = NormalLaw::kOverlapArea;
  def.contact.normal_stiffness = 1.0e4;
  def.contact.tangential_stiffness = 2.0e3;
  def.contact.friction_coefficient = 0.5;
  def.contact.normal_damping = 20.0;
  def.contact.tangential_damping = 10.0;
  def.contact.wall_damping = 20.0;
  return def;
}

// The busy boundary of the threads and spatial-sort tests: a mobile top wall (pushed by
// DriveAtStress) and a right wall moving out at a prescribed velocity.
inline void MobileTopPrescribedRight(PackingScene* s) {
  s->walls[3].motion = WallMotion::kMobile;
  s->walls[3].mass = 3.0;
  s->walls[3].damping = 10.0;
  s->walls[1].motion = WallMotion::kPrescribed;
  s->walls[1].velocity = 0.05;
}

// Steps w with the top wall (3) pushed by a stress of 15 times its length.
inline void DriveAtStress(World* w, int steps) {
  for (int k = 0; k < steps; ++k) {
    w->SetAppliedForce(3, 15.0 * w->WallLength(3));
    w->Step();
  }
}

}  // namespace dem::testing
