// dem/checkpoint.cc
// World::Save / Restore / StateHash. The checkpoint is the entire dynamic state in host byte
// order (little-endian on every machine we target): disks incl. the integrator's higher
// derivatives, walls, both contact lists with their histories (tangential springs, and the
// rolling springs when the scene has rolling resistance) and last forces, the neighbour
// search's reference positions (so that a restored run rebuilds at the same steps), time, step
// count, the energy ledger and the powers of the last evaluation (trapezoidal ledger). The
// configuration itself (WorldDef, radii, masses, walls' normals) is not stored: Restore() needs a
// World built from the same scene and checks a fingerprint of it.
#include <array>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

#include "dem/input_error.h"
#include "dem/state_hash.h"
#include "dem/world.h"

namespace dem {

namespace {

constexpr char kMagic[8] = {'R', 'T', 'C', 'H', 'D', 'E', 'M', '1'};
constexpr std::uint32_t kVersion = 1;

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <typename T>
  void Value(const T& v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void Array(const std::vector<T>& v) {
    Value(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) out_.write(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }

 private:
  std::ostream& out_;
};

class Reader {
 public:
  explicit Reader(std::istream& in) : in_(in) {}
  template <typename T>
  void Value(T* v) {
    in_.read(reinterpret_cast<char*>(v), sizeof(T));
    if (!in_) throw InputError({"checkpoint: truncated or unreadable stream"});
  }
  template <typename T>
  void Array(std::vector<T>* v, std::size_t expected = SIZE_MAX) {
    std::uint64_t n = 0;
    Value(&n);
    if (expected != SIZE_MAX && n != expected) {
      throw InputError({"checkpoint: array of " + std::to_string(n) + " entries where " +
                        std::to_string(expected) + " were expected"});
    }
    if (n > (std::uint64_t{1} << 36)) throw InputError({"checkpoint: corrupt array size"});
    v->resize(n);
    if (n) in_.read(reinterpret_cast<char*>(v->data()), n * sizeof(T));
    if (!in_) throw InputError({"checkpoint: truncated or unreadable stream"});
  }

 private:
  std::istream& in_;
};

// Every dynamic array of the disks, in a fixed order.
template <typename P>
auto ParticleStateArrays(P& p) {
  return std::array{
      &p.x, &p.y, &p.angle, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque, &p.ext_fx, &p.ext_fy};
}

template <typename Visitor, typename L>
void VisitLedger(Visitor&& v, L& l) {
  v(l.friction);
  v(l.viscous_contacts);
  v(l.viscous_walls);
  v(l.wall_dashpots);
  v(l.drag);
  v(l.boundary_work);
  v(l.external_work);
}

template <typename Visitor, typename W>
void VisitWall(Visitor&& v, W& w) {
  v(w.s);
  v(w.v);
  for (auto& d : w.deriv) v(d);
  v(w.v_half);
  v(w.step_displacement);
  v(w.particle_force);
  v(w.applied_force);
}

}  // namespace

std::uint64_t World::ConfigFingerprint() const {
  Fnv1a64 h;
  h.Value(particles_.size());
  h.Array(particles_.radius);
  h.Array(particles_.mass);
  h.Array(particles_.inv_mass);
  h.Array(particles_.inv_inertia);
  h.Value(walls_.size());
  for (const Wall& w : walls_) {
    h.Value(w.normal.x);
    h.Value(w.normal.y);
    h.Value(static_cast<int>(w.motion));
    h.Value(w.mass);
    h.Value(w.damping);
  }
  h.Value(static_cast<int>(def_.integrator));
  h.Value(def_.time_step);
  h.Value(def_.gear_c0);
  h.Value(static_cast<int>(def_.contact.normal_law));
  h.Value(static_cast<int>(def_.contact.tangential_law));
  h.Value(def_.contact.HasFriction());
  h.Value(def_.contact.HasWallFriction());
  // Rolling resistance (rolling_law.h) enters only when on, so that a checkpoint written before
  // it existed still matches a scene without it.
  if (def_.contact.HasRolling() || def_.contact.HasWallRolling()) {
    h.Value(def_.contact.HasRolling());
    h.Value(def_.contact.HasWallRolling());
  }
  return h.digest();
}

namespace {
// A checkpoint stores the arrays by slot and Restore() reads them into a freshly built world,
// whose slots are the scene's order: a world that re-sorts its slots has none (world.h).
void RefuseSorted(const WorldDef& def, const char* what) {
  if (def.spatial_sort) {
    throw InputError({std::string("checkpoint: ") + what +
                      " is not supported for a world with spatial_sort on (its disk slots are "
                      "re-sorted); run without spatial_sort to checkpoint"});
  }
}
}  // namespace

void World::Save(std::ostream& out) const {
  RefuseSorted(def_, "Save");
  Writer w(out);
  out.write(kMagic, sizeof(kMagic));
  w.Value(kVersion);
  w.Value(ConfigFingerprint());
  w.Value(time_);
  w.Value(step_);
  w.Value(static_cast<std::uint8_t>(has_external_));
  w.Value(power_viscous_contacts_);
  w.Value(power_viscous_walls_);
  w.Value(power_wall_dashpots_);
  w.Value(power_drag_);
  VisitLedger([&](const double& x) { w.Value(x); }, ledger_);
  for (const auto* a : ParticleStateArrays(particles_)) w.Array(*a);
  for (const auto* a : integrator_.StateArrays()) w.Array(*a);
  for (const Wall& wall : walls_) VisitWall([&](const double& x) { w.Value(x); }, wall);
  NeighborSearch& ns = const_cast<NeighborSearch&>(neighbors_);
  w.Array(ns.x_ref());
  w.Array(ns.y_ref());
  w.Array(ns.s_ref());
  w.Value(ns.mutable_rebuild_count());
  for (const ContactList* cl : {&pairs_, &wall_contacts_}) {
    w.Array(cl->key);
    w.Array(cl->i);
    w.Array(cl->j);
    w.Array(cl->xi);
    w.Array(cl->normal_force);
    w.Array(cl->tangential_force);
    w.Array(cl->sliding);
  }
  // The rolling springs, only when the scene has them (the fingerprint says whether it does).
  if (def_.contact.HasRolling()) w.Array(pairs_.rolling);
  if (def_.contact.HasWallRolling()) w.Array(wall_contacts_.rolling);
  if (!out) throw InputError({"checkpoint: write failed"});
}

void World::Restore(std::istream& in) {
  RefuseSorted(def_, "Restore");
  Reader r(in);
  char magic[sizeof(kMagic)];
  in.read(magic, sizeof(magic));
  if (!in || std::string(magic, sizeof(magic)) != std::string(kMagic, sizeof(kMagic))) {
    throw InputError({"checkpoint: not a ratchet DEM checkpoint (bad magic)"});
  }
  std::uint32_t version = 0;
  r.Value(&version);
  if (version != kVersion) {
    throw InputError({"checkpoint: version " + std::to_string(version) + ", expected " +
                      std::to_string(kVersion)});
  }
  std::uint64_t fingerprint = 0;
  r.Value(&fingerprint);
  if (fingerprint != ConfigFingerprint()) {
    throw InputError(
        {"checkpoint: written for a different scene (particles, walls, integrator, "
         "time step or contact model differ)"});
  }
  r.Value(&time_);
  r.Value(&step_);
  std::uint8_t ext = 0;
  r.Value(&ext);
  has_external_ = ext != 0;
  r.Value(&power_viscous_contacts_);
  r.Value(&power_viscous_walls_);
  r.Value(&power_wall_dashpots_);
  r.Value(&power_drag_);
  VisitLedger([&](double& x) { r.Value(&x); }, ledger_);
  const std::size_t n = particles_.size();
  for (auto* a : ParticleStateArrays(particles_)) r.Array(a, n);
  for (auto* a : integrator_.StateArrays()) r.Array(a);
  for (Wall& wall : walls_) VisitWall([&](double& x) { r.Value(&x); }, wall);
  r.Array(&neighbors_.x_ref());
  r.Array(&neighbors_.y_ref());
  r.Array(&neighbors_.s_ref());
  r.Value(&neighbors_.mutable_rebuild_count());
  for (ContactList* cl : {&pairs_, &wall_contacts_}) {
    r.Array(&cl->key);
    r.Array(&cl->i);
    r.Array(&cl->j);
    r.Array(&cl->xi);
    r.Array(&cl->normal_force);
    r.Array(&cl->tangential_force);
    r.Array(&cl->sliding);
    for (std::uint32_t i : cl->i) {
      if (i >= n) throw InputError({"checkpoint: contact refers to a missing particle"});
    }
  }
  pairs_.rolling.clear();
  wall_contacts_.rolling.clear();
  if (def_.contact.HasRolling()) r.Array(&pairs_.rolling, pairs_.size());
  if (def_.contact.HasWallRolling()) r.Array(&wall_contacts_.rolling, wall_contacts_.size());
  for (std::uint32_t j : pairs_.j) {
    if (j >= n) throw InputError({"checkpoint: contact refers to a missing particle"});
  }
  FillPairConstants(particles_, &pairs_);  // derived from the scene, not stored
  plan_.stale = true;                      // the lists were replaced
  for (std::uint32_t j : wall_contacts_.j) {
    if (j >= walls_.size()) throw InputError({"checkpoint: contact refers to a missing wall"});
  }
}

std::uint64_t World::StateHash() const {
  Fnv1a64 h;
  h.Value(time_);
  h.Value(step_);
  VisitLedger([&](const double& x) { h.Value(x); }, ledger_);
  for (const auto* a : {&particles_.x,
                        &particles_.y,
                        &particles_.angle,
                        &particles_.vx,
                        &particles_.vy,
                        &particles_.omega}) {
    h.Array(*a);
  }
  for (const auto* a : integrator_.StateArrays()) h.Array(*a);
  for (const Wall& wall : walls_) VisitWall([&](const double& x) { h.Value(x); }, wall);
  // Springs that are not zero: independent of how many idle candidates the skin admits.
  for (const ContactList* cl : {&pairs_, &wall_contacts_}) {
    for (std::size_t c = 0; c < cl->xi.size(); ++c) {
      if (cl->xi[c] != 0.0) {
        h.Value(cl->key[c]);
        h.Value(cl->xi[c]);
      }
    }
    for (std::size_t c = 0; c < cl->rolling.size(); ++c) {  // empty without rolling resistance
      if (cl->rolling[c] != 0.0) {
        h.Value(cl->key[c]);
        h.Value(cl->rolling[c]);
      }
    }
  }
  return h.digest();
}

}  // namespace dem
