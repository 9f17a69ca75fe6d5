// tests/dem/walls_test.cc
// Walls as degrees of freedom (walls.h): a mobile wall under a constant applied force settles
// where F_applied = F_particles, at the closed-form position; a bed of disks likewise; a
// prescribed wall moves at the imposed velocity; box geometry helpers.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/input_error.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

constexpr double kR = 0.5, kKn = 1.0e3;

WorldDef WallDefaults(IntegratorType it) {
  WorldDef def;
  def.integrator = it;
  def.time_step = 1e-4;
  def.skin = 0.05;
  def.density = 1.0 / (M_PI * kR * kR);  // m = 1
  def.contact.normal_law = NormalLaw::kHooke;
  def.contact.normal_stiffness = kKn;
  def.contact.tangential_law = TangentialLaw::kNone;
  def.contact.wall_damping = 5.0;
  return def;
}

TEST(MobileWall, SettlesWhereAppliedForceBalancesTheDiskForce) {
  // One disk between a fixed floor (n = +y, s = 0) and a mobile lid (n = -y, s = -y_lid)
  // pushed down by F: each contact carries k_n delta = F, so y_disk = R - delta and
  // y_lid = 2 R - 2 delta, delta = F / k_n.
  const double force = 5.0, delta = force / kKn;
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    std::vector<WallDef> walls(2);
    walls[0].normal = {0, 1};
    walls[1].normal = {0, -1};
    walls[1].position = -2 * kR;  // just touching
    walls[1].motion = WallMotion::kMobile;
    walls[1].mass = 1.0;
    walls[1].damping = 20.0;  // c_w [N s/m]
    walls[1].applied_force = force;
    ParticleDef p;
    p.radius = kR;
    p.position = {0, kR};
    World w(WallDefaults(it), {p}, walls);
    w.Run(100000);  // 10 s, many damping times
    EXPECT_NEAR(w.WallForce(1), force, 1e-9) << ToString(it);
    EXPECT_NEAR(w.WallForce(0), force, 1e-9) << ToString(it);
    EXPECT_NEAR(-w.WallPosition(1), 2 * kR - 2 * delta, 1e-12) << ToString(it);
    EXPECT_NEAR(w.particles().y[0], kR - delta, 1e-12) << ToString(it);
    EXPECT_NEAR(w.WallVelocity(1), 0.0, 1e-12) << ToString(it);
  }
}

TEST(MobileWall, BedOfDisksCarriesTheAppliedForce) {
  // Five disks of different radii side by side on the floor, lid of mass 2 with F = 12: in
  // equilibrium sum of lid contact forces = F, and only the tallest disk touches the lid.
  const double force = 12.0;
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    std::vector<ParticleDef> ps;
    const double radii[5] = {0.50, 0.45, 0.48, 0.40, 0.44};
    double x = 0;
    for (double r : radii) {
      ParticleDef p;
      p.radius = r;
      p.position = {x + r, r};
      x += 2 * r + 0.01;
      ps.push_back(p);
    }
    std::vector<WallDef> walls(2);
    walls[0].normal = {0, 1};
    walls[1].normal = {0, -1};
    walls[1].position = -1.0;
    walls[1].motion = WallMotion::kMobile;
    walls[1].mass = 2.0;
    walls[1].damping = 30.0;
    walls[1].applied_force = force;
    World w(WallDefaults(it), ps, walls);
    w.Run(100000);
    EXPECT_NEAR(w.WallForce(1), force, 1e-9);
    EXPECT_NEAR(-w.WallPosition(1), 1.0 - 2 * force / kKn, 1e-12);
    std::size_t lid_contacts = 0;
    for (const ContactInfo& c : w.Contacts()) lid_contacts += c.with_wall && c.j == 1;
    EXPECT_EQ(lid_contacts, 1u);
  }
}

TEST(PrescribedWall, MovesAtTheImposedVelocityAndReportsTheDiskForce) {
  for (IntegratorType it : {IntegratorType::kGear5, IntegratorType::kVelocityVerlet}) {
    std::vector<WallDef> walls(2);
    walls[0].normal = {0, 1};
    walls[1].normal = {0, -1};
    walls[1].position = -2 * kR;
    walls[1].motion = WallMotion::kPrescribed;
    walls[1].velocity = 1e-3;  // inwards
    ParticleDef p;
    p.radius = kR;
    p.position = {0, kR};
    WorldDef def = WallDefaults(it);
    World w(def, {p}, walls);
    w.Run(10000);
    EXPECT_NEAR(-w.WallPosition(1), 2 * kR - 1e-3 * w.time(), 1e-11);  // 1e4 additions
    // Quasi-static squeeze of two springs in series: the disk moves at v/2, so each contact
    // closes at v/2 and F = k_n (v t) / 2 + gamma_b m v / 2 (Eq. 9 dashpot), up to the small
    // dynamic part of the disk bouncing between the walls (damped by gamma_b).
    const double v = 1e-3;
    EXPECT_NEAR(
        w.WallForce(1), kKn * v * w.time() / 2 + def.contact.wall_damping * 1.0 * v / 2, 1e-4);
    // Work done on the disk by the moving wall = stored + dissipated.
    const double stored = w.Stored().Total();
    EXPECT_NEAR(w.ledger().boundary_work,
                stored + w.ledger().Dissipated(),
                1e-6 * w.ledger().boundary_work);
    w.SetWallVelocity(1, 0.0);
    const double s = w.WallPosition(1);
    w.Run(100);
    EXPECT_EQ(w.WallPosition(1), s);
  }
}

TEST(BoxWalls, LayoutAndLengths) {
  const auto walls = BoxWalls(-1, 3, 0.5, 2.5);
  WorldDef def = WallDefaults(IntegratorType::kGear5);
  ParticleDef p;
  p.radius = 0.3;
  p.position = {1, 1.5};
  World w(def, {p}, walls);
  EXPECT_DOUBLE_EQ(w.WallLength(0), 2.0);  // left: height
  EXPECT_DOUBLE_EQ(w.WallLength(3), 4.0);  // top: width
  EXPECT_EQ(-w.WallPosition(1), 3.0);
}

TEST(Health, ReportsLargeOverlapsAndBlowUps) {
  WorldDef def = WallDefaults(IntegratorType::kVelocityVerlet);
  ParticleDef a, b;
  a.radius = b.radius = 0.5;
  b.position = {0.95, 0};  // delta / R = 0.1
  World ok(def, {a, b}, {});
  EXPECT_TRUE(ok.CheckHealth().ok);
  EXPECT_NEAR(ok.CheckHealth().max_overlap_ratio, 0.1, 1e-12);
  EXPECT_FALSE(ok.CheckHealth(0.05).ok);
  // A disk pre-compressed between two walls, integrated beyond the Verlet limit (omega dt =
  // 3 > 2): the oscillation grows until the overlap is absurd, which is reported.
  def.time_step = 3.0 / std::sqrt(2 * kKn / 1.0);
  std::vector<WallDef> walls(2);
  walls[0].normal = {1, 0};
  walls[1].normal = {-1, 0};
  walls[1].position = -0.98;
  ParticleDef c;
  c.radius = 0.5;
  c.position = {0.5, 0};
  World bad(def, {c}, walls);
  EXPECT_TRUE(bad.CheckHealth().ok);
  bad.Run(200);
  const HealthReport h = bad.CheckHealth();
  EXPECT_FALSE(h.ok);
  EXPECT_FALSE(h.message.empty());
}

TEST(WorldDef, InvalidSceneReportsEveryProblem) {
  WorldDef def = WallDefaults(IntegratorType::kGear5);
  def.time_step = -1;
  std::vector<WallDef> walls(1);
  walls[0].motion = WallMotion::kMobile;  // no mass
  ParticleDef p;
  p.radius = 0;
  try {
    World w(def, {p}, walls);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 3u) << e.what();
    EXPECT_NE(std::string(e.what()).find("WorldDef::time_step = -1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("particles[0].radius = 0"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("walls[0].mass = 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace dem
