// tests/dem/integrator_test.cc
// Gear-5 and velocity Verlet on a harmonic oscillator built from the engine itself: one disk
// pre-compressed between two fixed Hooke walls (Eq. 9), so both contacts stay closed and the
// force is exactly linear: m x'' = -2 k_n (x - x_c) - 2 gamma_b m x'.
// Checks: measured convergence order of the position error, order of the energy drift without
// damping, which Gear corrector c0 is better on the damped oscillator, and the stability limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "dem/stability.h"
#include "dem/world.h"

namespace dem {
namespace {

constexpr double kRadius = 0.5, kMass = 1.0, kStiffness = 1.0, kPreload = 0.1, kAmplitude = 0.05;

// The two fixed walls `length` apart, at x = 0 and x = length, facing each other.
std::vector<WallDef> Walls(double length) {
  std::vector<WallDef> walls(2);
  walls[0].normal = {1, 0};
  walls[0].position = 0;
  walls[1].normal = {-1, 0};
  walls[1].position = -length;
  return walls;
}

struct OscillatorResult {
  double position_error;  // |x - x_exact| at the end
  double energy_error;    // max |E + D - E0| / E0 over the run
  double energy_growth;   // E_end / E_0 (undamped)
  double energy_max;      // max E / E_0 over the run
};

OscillatorResult RunOscillator(
    IntegratorType it, double c0, double steps_per_period, double gamma_b, int periods) {
  WorldDef def;
  def.contact.normal_law = NormalLaw::kHooke;
  def.contact.tangential_law = TangentialLaw::kNone;
  def.contact.normal_stiffness = kStiffness;
  def.contact.wall_damping = gamma_b;
  def.integrator = it;
  def.gear_c0 = c0;
  def.skin = 0.1;
  def.density = kMass / (M_PI * kRadius * kRadius);
  const double length = 2 * kRadius - 2 * kPreload;
  const double w0 = std::sqrt(2 * kStiffness / kMass), g = 2 * gamma_b;
  def.time_step = 2 * M_PI / w0 / steps_per_period;
  // Start where x''' = -w0^2 v - g a vanishes, so that Gear's zero-initialised x''' is exact
  // and the measured order is the integrator's, not that of its start-up (x'''' is still
  // initialised to 0: the remaining start-up error is O(dt^4) in velocity).
  const double v0 = g * w0 * w0 * kAmplitude / (w0 * w0 - g * g);
  std::vector<ParticleDef> p(1);
  p[0].radius = kRadius;
  p[0].position = {length / 2 + kAmplitude, 0};
  p[0].velocity = {v0, 0};
  const std::vector<WallDef> walls = Walls(length);
  World w(def, p, walls);
  const double e0 = w.Stored().Total();
  OscillatorResult r{0, 0, 0, 0};
  // End a quarter period past a whole number of periods (not at a turning point, where phase
  // errors would show up squared).
  const int steps = static_cast<int>(steps_per_period * (periods + 0.25));
  for (int s = 0; s < steps; ++s) {
    w.Step();
    r.energy_max = std::max(r.energy_max, w.Stored().Total() / e0);
    r.energy_error =
        std::max(r.energy_error, std::abs(w.Stored().Total() + w.ledger().Dissipated() - e0) / e0);
  }
  const double t = w.time(), wd = std::sqrt(w0 * w0 - g * g / 4);
  const double exact = std::exp(-g / 2 * t) * (kAmplitude * std::cos(wd * t) +
                                               (v0 + g * kAmplitude / 2) / wd * std::sin(wd * t));
  r.position_error = std::abs(w.particles().x[0] - length / 2 - exact);
  r.energy_growth = w.Stored().Total() / e0;
  return r;
}

double Order(double coarse, double fine) { return std::log2(coarse / fine); }

TEST(Convergence, VerletIsSecondOrderInPosition) {
  for (double gamma : {0.0, 0.1}) {
    const double e1 =
        RunOscillator(IntegratorType::kVelocityVerlet, kGearC0Standard, 100, gamma, 10)
            .position_error;
    const double e2 =
        RunOscillator(IntegratorType::kVelocityVerlet, kGearC0Standard, 200, gamma, 10)
            .position_error;
    const double e3 =
        RunOscillator(IntegratorType::kVelocityVerlet, kGearC0Standard, 400, gamma, 10)
            .position_error;
    EXPECT_NEAR(Order(e1, e2), 2.0, 0.1) << "gamma_b = " << gamma;
    EXPECT_NEAR(Order(e2, e3), 2.0, 0.1) << "gamma_b = " << gamma;
  }
}

TEST(Convergence, Gear5IsFifthOrderOrBetterInPosition) {
  // Measured: ~5.8 undamped, ~5.0 damped (100 -> 200 -> 400 steps per period).
  for (double gamma : {0.0, 0.1}) {
    const double e1 =
        RunOscillator(IntegratorType::kGear5, kGearC0Standard, 50, gamma, 10).position_error;
    const double e2 =
        RunOscillator(IntegratorType::kGear5, kGearC0Standard, 100, gamma, 10).position_error;
    const double e3 =
        RunOscillator(IntegratorType::kGear5, kGearC0Standard, 200, gamma, 10).position_error;
    EXPECT_GT(Order(e1, e2), 4.7) << "gamma_b = " << gamma;
    EXPECT_GT(Order(e2, e3), 4.7) << "gamma_b = " << gamma;
    EXPECT_LT(Order(e2, e3), 6.5) << "gamma_b = " << gamma;
  }
}

// World::SetIntegrator mid-run (a stage cycled by another scheme than it compressed with,
// Integrator::SwitchTo): Gear-5 for 3 periods, then Verlet. The switched run must follow a fresh
// Verlet run started from the Gear state at the switch (whose accelerations are F(x)/m) far
// closer than Verlet's own error: a state that lost its accelerations at the switch would be
// off by a dt^2/2 at once, a fifth of that error here. And back to Gear: its higher derivatives
// start from zero, as at the start of a run, and it keeps its order from there.
TEST(SwitchTo, TheStateCarriesOverBetweenTheSchemes) {
  WorldDef def;
  def.contact.normal_law = NormalLaw::kHooke;
  def.contact.tangential_law = TangentialLaw::kNone;
  def.contact.normal_stiffness = kStiffness;
  def.skin = 0.1;
  def.density = kMass / (M_PI * kRadius * kRadius);
  const double length = 2 * kRadius - 2 * kPreload, w0 = std::sqrt(2 * kStiffness / kMass);
  def.time_step = 2 * M_PI / w0 / 100;
  std::vector<ParticleDef> p(1);
  p[0].radius = kRadius;
  p[0].position = {length / 2 + kAmplitude, 0};
  const std::vector<WallDef> walls = Walls(length);
  World w(def, p, walls);
  w.Run(300);
  EXPECT_EQ(w.integrator(), IntegratorType::kGear5);
  WorldDef vdef = def;
  vdef.integrator = IntegratorType::kVelocityVerlet;
  std::vector<ParticleDef> at = p;
  at[0].position = {w.particles().x[0], w.particles().y[0]};
  at[0].velocity = {w.particles().vx[0], w.particles().vy[0]};
  World fresh(vdef, at, walls);
  w.SetIntegrator(IntegratorType::kVelocityVerlet);
  EXPECT_EQ(w.integrator(), IntegratorType::kVelocityVerlet);
  w.Run(725);
  fresh.Run(725);
  const double t = w.time();
  const double exact = kAmplitude * std::cos(w0 * t);  // undamped, from rest at +A
  const double verlet_error = std::abs(fresh.particles().x[0] - length / 2 - exact);
  ASSERT_GT(verlet_error, 1e-6);
  EXPECT_LT(std::abs(w.particles().x[0] - fresh.particles().x[0]), 0.01 * verlet_error);
  EXPECT_LT(std::abs(w.particles().vx[0] - fresh.particles().vx[0]), 0.01 * w0 * verlet_error);
  // Back to Gear for the rest: the error stays Verlet's (Gear adds little over a period).
  w.SetIntegrator(IntegratorType::kGear5);
  fresh.Run(100);
  w.Run(100);
  EXPECT_EQ(w.integrator(), IntegratorType::kGear5);
  const double exact2 = kAmplitude * std::cos(w0 * w.time());
  EXPECT_NEAR(w.particles().x[0] - length / 2, exact2, 2 * verlet_error);
  // A second switch to the same scheme changes nothing.
  const std::uint64_t h = w.StateHash();
  w.SetIntegrator(IntegratorType::kGear5);
  EXPECT_EQ(w.StateHash(), h);
}

TEST(EnergyConservation, DriftShrinksAtTheIntegratorsOrderWithoutDamping) {
  // Verlet: bounded energy error O(dt^2). Gear-5: O(dt^4) measured over 10 periods.
  const auto v = [](int n) {
    return RunOscillator(IntegratorType::kVelocityVerlet, kGearC0Standard, n, 0, 10).energy_error;
  };
  EXPECT_NEAR(Order(v(100), v(200)), 2.0, 0.1);
  EXPECT_NEAR(Order(v(200), v(400)), 2.0, 0.1);
  const auto g = [](int n) {
    return RunOscillator(IntegratorType::kGear5, kGearC0Standard, n, 0, 10).energy_error;
  };
  EXPECT_GT(Order(g(100), g(200)), 3.7);
  EXPECT_GT(Order(g(200), g(400)), 3.7);
  EXPECT_LT(g(200), 1e-7);
}

TEST(GearCorrector, ThreeTwentiethsIsSlightlyBetterDampedButGrowsUndamped) {
  // The measurement behind docs/engine.md: on the damped oscillator (zeta ~ 0.07 and 0.2) c0 =
  // 3/20 gives a smaller position error than 3/16 at every dt tried, by a few percent only;
  // without damping 3/20 lets the energy grow (weak instability) while 3/16 is stable.
  for (double gamma : {0.1, 0.3}) {
    for (int n : {50, 100, 200}) {
      const double a =
          RunOscillator(IntegratorType::kGear5, 3.0 / 16.0, n, gamma, 5).position_error;
      const double b =
          RunOscillator(IntegratorType::kGear5, 3.0 / 20.0, n, gamma, 5).position_error;
      EXPECT_LT(b, a) << "gamma_b = " << gamma << ", steps/period = " << n;
      EXPECT_GT(b, 0.5 * a) << "the advantage is small";
    }
  }
  const double growth_316 =
      RunOscillator(IntegratorType::kGear5, 3.0 / 16.0, 30, 0, 300).energy_growth;
  const double growth_320 =
      RunOscillator(IntegratorType::kGear5, 3.0 / 20.0, 30, 0, 300).energy_growth;
  EXPECT_LT(growth_316, 1.0);         // 3/16 dissipates slightly
  EXPECT_GT(growth_320, 1.0 + 1e-5);  // 3/20 gains energy
}

TEST(Stability, CriticalOmegaDtOfEachIntegrator) {
  // omega dt just below / above the documented critical value (stability.h).
  const double w0 = std::sqrt(2 * kStiffness / kMass);
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    const double critical = CriticalOmegaDt(it);
    const auto max_energy = [&](double omega_dt) {
      // 1e5 steps: near its limit Gear-5 grows slowly (x1.09 per 1e5 steps at omega dt = 0.32).
      const double n = 2 * M_PI / omega_dt;
      return RunOscillator(it, kGearC0Standard, n, 0, static_cast<int>(1e5 / n)).energy_max;
    };
    (void)w0;
    // Below the limit the energy stays bounded: Gear within 0.1 %; Verlet's shadow-energy
    // oscillation is 1 / (1 - (omega dt / 2)^2) = 5.3 at 0.9 x 2. Above it grows without bound.
    EXPECT_LT(max_energy(0.9 * critical), it == IntegratorType::kGear5 ? 1.001 : 6.0)
        << ToString(it);
    // Gear-5's growth starts slowly past the limit (x1.5 per 1e5 steps at 1.2 x), hence 1.4 x.
    // Growth saturates once the amplitude exceeds the preload (a wall contact opens, E/E0 = 4).
    EXPECT_GT(max_energy(1.4 * critical), 3.0) << ToString(it);
  }
}

// The predictor and corrector loops run in the widest vector form the CPU has (integrator.cc,
// target_clones). They go disk by disk, so a disk must get the same bits whether it is one of a
// long vector-processed range or integrated alone (a range of one runs the scalar remainder).
// 1003 disks: the ranges have vector bodies and remainders of every width.
TEST(VectorLoops, ADiskGetsTheSameBitsInALongRangeAsAlone) {
  for (IntegratorType type : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    constexpr std::size_t n = 1003;
    constexpr double dt = 0.013;
    std::uint64_t s = 0x2545f4914f6cdd1dull;
    const auto uniform = [&s] {  // SplitMix64 on [-1, 1)
      std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-52 - 1.0;
    };
    Particles p;
    for (auto* a : {&p.x, &p.y, &p.angle, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque,
                    &p.inv_mass, &p.inv_inertia}) {
      a->resize(n);
      for (double& v : *a) v = uniform();
    }
    Integrator range;
    range.Init(type, 3.0 / 16.0, n);
    for (auto* a : range.StateArrays()) {
      for (double& v : *a) v = uniform();
    }
    Integrator alone = range;
    Particles q = p;
    range.PredictDisks(dt, &p, 0, n);
    range.CorrectDisks(dt, &p, 0, n);
    for (std::size_t k = 0; k < n; ++k) alone.PredictDisks(dt, &q, k, k + 1);
    for (std::size_t k = 0; k < n; ++k) alone.CorrectDisks(dt, &q, k, k + 1);
    const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
      return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
    };
    EXPECT_TRUE(same(p.x, q.x) && same(p.y, q.y) && same(p.angle, q.angle));
    EXPECT_TRUE(same(p.vx, q.vx) && same(p.vy, q.vy) && same(p.omega, q.omega));
    const auto ra = range.StateArrays(), aa = alone.StateArrays();
    for (std::size_t i = 0; i < ra.size(); ++i) {
      EXPECT_TRUE(same(*ra[i], *aa[i])) << "integrator state array " << i;
    }
  }
}

}  // namespace
}  // namespace dem
