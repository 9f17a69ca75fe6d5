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

#include "dem/force_kernels.h"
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

// Two bodies driven through the kernels (force_kernels.h) by imposed step displacements: at rest
// (velocities 0), unit masses, the step's displacement in ux, uy, uphi (u_scale 1). Input()
// zeroes the forces and points a KernelInput at these arrays.
struct DrivenBodies {
  std::vector<double> radius, inv_radius, x{0.0, 0.0}, y{0.0, 0.0};
  std::vector<double> ux{0.0, 0.0}, uy{0.0, 0.0}, uphi{0.0, 0.0};
  std::vector<double> fx{0.0, 0.0}, fy{0.0, 0.0}, torque{0.0, 0.0};
  std::vector<double> zero{0.0, 0.0}, one{1.0, 1.0};

  DrivenBodies(double r_i, double r_j) : radius{r_i, r_j}, inv_radius{1.0 / r_i, 1.0 / r_j} {}
  // Body i at angle psi from body j (at the origin) with overlap delta, and the contact list of
  // that one pair (history zero).
  ContactList PlacePair(double delta, double psi) {
    const double d = radius[0] + radius[1] - delta;
    x = {d * std::cos(psi), 0.0};
    y = {d * std::sin(psi), 0.0};
    ContactList cl;
    cl.Resize(1, true);
    cl.key[0] = PairKey(0, 1);
    cl.i[0] = 0;
    cl.j[0] = 1;
    cl.reduced_mass = {0.5};
    cl.inv_contact_length = {1.0 / (radius[0] + radius[1])};
    return cl;
  }
  // One step: body i moves by (dx, dy) and turns by dphi_i, body j turns by dphi_j, then
  // evaluate() runs the kernels. Returns the work the driver does over the step (minus the
  // contact's, trapezoid rule: exact for springs, whose force is linear in the motion).
  template <typename Evaluate>
  double Step(double dx, double dy, double dphi_i, double dphi_j, Evaluate&& evaluate) {
    const double fx0 = fx[0], fy0 = fy[0], t0 = torque[0], tj0 = torque[1];
    x[0] += dx;
    y[0] += dy;
    ux = {dx, 0.0};
    uy = {dy, 0.0};
    uphi = {dphi_i, dphi_j};
    evaluate();
    return -0.5 * ((fx0 + fx[0]) * dx + (fy0 + fy[0]) * dy + (t0 + torque[0]) * dphi_i +
                   (tj0 + torque[1]) * dphi_j);
  }
  // n steps of the same motion; returns the driver's work.
  template <typename Evaluate>
  double Repeat(int n, double dx, double dy, double dphi_i, double dphi_j, Evaluate&& evaluate) {
    double w = 0.0;
    for (int k = 0; k < n; ++k) w += Step(dx, dy, dphi_i, dphi_j, evaluate);
    return w;
  }
  internal::KernelInput Input(double k_n, double k_t, double mu) {
    fx = {0.0, 0.0};
    fy = {0.0, 0.0};
    torque = {0.0, 0.0};
    internal::KernelInput in{};
    in.x = x.data();
    in.y = y.data();
    in.vx = zero.data();
    in.vy = zero.data();
    in.omega = zero.data();
    in.radius = radius.data();
    in.inv_radius = inv_radius.data();
    in.mass = one.data();
    in.inv_mass = one.data();
    in.ux = ux.data();
    in.uy = uy.data();
    in.uphi = uphi.data();
    in.u_scale = 1.0;
    in.fx = fx.data();
    in.fy = fy.data();
    in.torque = torque.data();
    in.k_n = k_n;
    in.k_t = k_t;
    in.mu = mu;
    return in;
  }
};

// The busy boundary of the threads and spatial-sort tests: a mobile top wall (pushed by
// DriveAtStress) and a right wall at a prescribed velocity.
inline void MobileTopPrescribedRight(PackingScene* s) {
  s->walls[3].motion = WallMotion::kMobile;
  s->walls[3].mass = 3.0;
  s->walls[3].damping = 10.0;
  s->walls[1].motion = WallMotion::kPrescribed;
  s->walls[1].velocity = 0.05;
}

// A frictional packing of n disks (radii grown by 15 % so that most lattice neighbours push each
// other) with a mobile top wall, a prescribed right wall moving in and wall friction: the
// determinism, checkpoint and thread tests' scene.
struct MovingWallScene {
  WorldDef def;
  PackingScene s;
};
inline MovingWallScene MakeMovingWallScene(IntegratorType it, int n, std::uint64_t seed,
                                           double grow = 1.0) {
  MovingWallScene sc{FrictionalDef(it, 2e-4), MakeLatticePacking(n, seed, 0.5)};
  for (ParticleDef& p : sc.s.particles) p.radius *= grow;
  sc.def.contact.wall_friction_coefficient = 0.3;
  MobileTopPrescribedRight(&sc.s);
  return sc;
}

// Steps w with the top wall (3) pushed by a stress of 15 times its length.
inline void DriveAtStress(World* w, int steps) {
  for (int k = 0; k < steps; ++k) {
    w->SetAppliedForce(3, 15.0 * w->WallLength(3));
    w->Step();
  }
}

}  // namespace dem::testing
