// dem/world.cc
#include "dem/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "dem/contact_geometry.h"
#include "dem/contact_law.h"
#include "dem/force_kernels.h"
#include "dem/input_error.h"
#include "dem/rolling_law.h"
#include "dem/simd.h"
#include "dem/spatial_sort.h"
#include "dem/tangential_law.h"

namespace dem {

std::string_view ToString(WallMotion m) {
  switch (m) {
    case WallMotion::kFixed:
      return "fixed";
    case WallMotion::kPrescribed:
      return "prescribed";
    case WallMotion::kMobile:
      return "mobile";
  }
  return "?";
}

namespace {
template <typename T>
void Check(bool ok,
           const std::string& field,
           T value,
           const char* constraint,
           std::vector<std::string>* out) {
  if (ok) return;
  std::ostringstream s;
  s << field << " = " << value << ", violated constraint: " << constraint;
  out->push_back(s.str());
}
}  // namespace

void WorldDef::Validate(std::vector<std::string>* d) const {
  contact.Validate(d);
  Check(std::isfinite(time_step) && time_step > 0, "WorldDef::time_step", time_step, "> 0", d);
  Check(std::isfinite(skin) && skin > 0, "WorldDef::skin", skin, "> 0", d);
  Check(std::isfinite(density) && density > 0, "WorldDef::density", density, "> 0", d);
  Check(global_damping >= 0, "WorldDef::global_damping", global_damping, ">= 0", d);
  Check(gear_c0 > 0 && gear_c0 < 1, "WorldDef::gear_c0", gear_c0, "in (0, 1)", d);
  Check(threads >= 1, "WorldDef::threads", threads, ">= 1", d);
}

std::vector<WallDef> BoxWalls(double x0, double x1, double y0, double y1) {
  std::vector<WallDef> w(4);
  w[0].normal = {1, 0};
  w[0].position = x0;
  w[1].normal = {-1, 0};
  w[1].position = -x1;
  w[2].normal = {0, 1};
  w[2].position = y0;
  w[3].normal = {0, -1};
  w[3].position = -y1;
  return w;
}

World::World(const WorldDef& def,
             const std::vector<ParticleDef>& particles,
             const std::vector<WallDef>& walls)
    : def_(def), neighbors_(def.skin) {
  std::vector<std::string> diag;
  def_.Validate(&diag);
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const ParticleDef& p = particles[k];
    const std::string f = "particles[" + std::to_string(k) + "]";
    Check(std::isfinite(p.radius) && p.radius > 0, f + ".radius", p.radius, "> 0", &diag);
    Check(std::isfinite(p.position.x) && std::isfinite(p.position.y),
          f + ".position",
          "non-finite",
          "finite",
          &diag);
  }
  if (particles.size() >= std::numeric_limits<std::uint32_t>::max()) {
    diag.push_back("too many particles for 32-bit ids");
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const WallDef& w = walls[k];
    const std::string f = "walls[" + std::to_string(k) + "]";
    Check(Length(w.normal) > 0, f + ".normal", "zero", "non-zero", &diag);
    if (w.motion == WallMotion::kMobile) {
      Check(
          std::isfinite(w.mass) && w.mass > 0, f + ".mass", w.mass, "> 0 for a mobile wall", &diag);
      Check(w.damping >= 0, f + ".damping", w.damping, ">= 0", &diag);
    }
  }
  if (!diag.empty()) throw InputError(diag);

  const std::size_t n = particles.size();
  particles_.Resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const ParticleDef& d = particles[k];
    const double rho = d.density > 0 ? d.density : def_.density;
    const double m = rho * M_PI * d.radius * d.radius;  // unit thickness
    particles_.id[k] = static_cast<std::uint32_t>(k);
    particles_.x[k] = d.position.x;
    particles_.y[k] = d.position.y;
    particles_.angle[k] = d.angle;
    particles_.radius[k] = d.radius;
    particles_.inv_radius[k] = 1.0 / d.radius;
    particles_.mass[k] = m;
    if (!d.fixed) {
      particles_.vx[k] = d.velocity.x;
      particles_.vy[k] = d.velocity.y;
      particles_.inv_mass[k] = 1.0 / m;
      if (!d.fixed_rotation) {
        particles_.omega[k] = d.angular_velocity;
        particles_.inv_inertia[k] = 2.0 / (m * d.radius * d.radius);  // I = m R^2 / 2
      }
    }
  }
  walls_.resize(walls.size());
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const WallDef& d = walls[k];
    Wall& w = walls_[k];
    const double l = Length(d.normal);
    w.normal = {d.normal.x / l, d.normal.y / l};
    w.motion = d.motion;
    w.mass = d.mass;
    w.damping = d.damping;
    w.applied_force = d.applied_force;
    w.s = d.position;
    w.v = d.motion == WallMotion::kFixed ? 0.0 : d.velocity;
  }
  integrator_.Init(def_.integrator, def_.gear_c0, n);
  x_old_.resize(n);
  y_old_.resize(n);

  // Pick the kernels once: one instantiation per normal law, tangential law, friction and
  // damping.
  // Rolling resistance (rolling_law.h) adds one instantiation with friction, per damping flag.
  const ContactModel& c = def_.contact;
  // The vector pair kernel where the CPU has it (simd.h; not with rolling resistance): two more
  // instantiations per flag pair, AVX2 and AVX-512.
  const bool fr = c.HasFriction(), dm = c.HasDamping();
  simd_path_ = c.HasRolling() ? SimdPath::kScalar : SelectedSimdPath();
  const SimdPath simd = simd_path_;
  pair_kernel_ = WithNormalLaw(c.normal_law, [&](auto law) {
    return WithTangentialLaw(c.tangential_law, [&](auto tlaw) {
      using L = decltype(law);
      using T = decltype(tlaw);
      if (c.HasRolling()) {
        return dm ? PairKernel{&PairKernelImpl<L, T, true, true, true>}
                  : PairKernel{&PairKernelImpl<L, T, true, false, true>};
      }
      return internal::WithFlags(fr, dm, [simd](auto f, auto d) -> PairKernel {
        constexpr bool kF = decltype(f)::value, kD = decltype(d)::value;
#if RATCHET_HAVE_AVX2_KERNEL
        if (simd == SimdPath::kAvx512) return &PairKernelImpl<L, T, kF, kD, false, SimdPath::kAvx512>;
        if (simd == SimdPath::kAvx2) return &PairKernelImpl<L, T, kF, kD, false, SimdPath::kAvx2>;
#else
        (void)simd;
#endif
        return &PairKernelImpl<L, T, kF, kD>;
      });
    });
  });
  const bool wfr = c.HasWallFriction(), wdm = c.wall_damping > 0;
  wall_kernel_ = WithTangentialLaw(c.tangential_law, [&](auto tlaw) {
    using T = decltype(tlaw);
    if (c.HasWallRolling()) {
      return wdm ? WallKernel{&WallKernelImpl<T, true, true, true>}
                 : WallKernel{&WallKernelImpl<T, true, false, true>};
    }
    return internal::WithFlags(wfr, wdm, [](auto f, auto d) -> WallKernel {
      return &WallKernelImpl<T, decltype(f)::value, decltype(d)::value>;
    });
  });
  SetThreads(def_.threads);

  neighbors_.set_slot_keys(def_.spatial_sort);
  if (def_.spatial_sort) SortSpatially();
  RebuildNeighbours();
  // Initial evaluation: the step displacement is zero, so no spring moves.
  EvaluateForces();
  integrator_.InitialAccelerations(particles_, &walls_);
  ledger_ = EnergyLedger{};
}

namespace {
internal::KernelInput MakeKernelInput(const WorldDef& def, Particles* p, const Integrator& integ) {
  internal::KernelInput in;
  in.x = p->x.data();
  in.y = p->y.data();
  in.vx = p->vx.data();
  in.vy = p->vy.data();
  in.omega = p->omega.data();
  in.radius = p->radius.data();
  in.inv_radius = p->inv_radius.data();
  in.mass = p->mass.data();
  in.inv_mass = p->inv_mass.data();
  in.ux = integ.disp_x();
  in.uy = integ.disp_y();
  in.uphi = integ.disp_phi();
  in.u_scale = integ.disp_scale(def.time_step);
  in.fx = p->fx.data();
  in.fy = p->fy.data();
  in.torque = p->torque.data();
  const ContactModel& c = def.contact;
  in.k_n = c.normal_stiffness;
  in.k_t = c.tangential_stiffness;
  in.mu = c.friction_coefficient;
  in.gamma_n = c.normal_damping;
  in.gamma_t = c.tangential_damping;
  in.mu_wall = c.wall_friction_coefficient;
  in.gamma_wall = c.wall_damping;
  in.mu_r = c.rolling_friction;
  return in;
}
}  // namespace

template <typename Law, typename TLaw, bool F, bool D, bool R, SimdPath S>
void World::PairKernelImpl(
    World* w, std::size_t begin, std::size_t end, std::size_t slot, double* visc, double* fric) {
  const internal::KernelInput in = MakeKernelInput(w->def_, &w->particles_, w->integrator_);
  internal::KernelOutput out;
  if (slot != kScatter) {
    const internal::SlotForces sink{&w->slots_, slot - begin};
    internal::PairForces<Law, TLaw, F, D, R, S>(in, &w->pairs_, begin, end, sink, &out);
  } else {
    const internal::ScatterForces sink{in.fx, in.fy, in.torque};
    internal::PairForces<Law, TLaw, F, D, R, S>(in, &w->pairs_, begin, end, sink, &out);
  }
  *visc = out.viscous_power;
  *fric = out.friction;
}

template <typename TLaw, bool F, bool D, bool R>
void World::WallKernelImpl(
    World* w, std::size_t begin, std::size_t end, bool to_slots, double* visc, double* fric) {
  const internal::KernelInput in = MakeKernelInput(w->def_, &w->particles_, w->integrator_);
  internal::KernelOutput out;
  if (to_slots) {
    internal::WallForces<TLaw, F, D, R>(
        in, &w->walls_, &w->wall_contacts_, begin, end, internal::SlotForces{&w->slots_}, &out);
  } else {
    internal::WallForces<TLaw, F, D, R>(in,
                                     &w->walls_,
                                     &w->wall_contacts_,
                                     begin,
                                     end,
                                     internal::ScatterForces{in.fx, in.fy, in.torque},
                                     &out);
  }
  *visc = out.viscous_power;
  *fric = out.friction;
}

namespace {
// The energy sums of one evaluation are taken over fixed blocks of contacts and of disks, and the
// blocks' sums added in block order, whatever the number of threads (the blocks, not the
// threads, fix the order of the additions). Each thread takes whole blocks.
constexpr std::size_t kContactBlock = 512;  // pair contacts per block
constexpr std::size_t kDiskBlock = 512;     // disks per block (drag power)
// What a disk-wall candidate costs in pair candidates, for the balance of a threaded step's first
// phase (team_plan.h; the wall kernel is scalar, the pair kernel vector): bench/README.md.
constexpr double kWallCandidateCost = 2.5;

std::size_t BlockCount(std::size_t n, std::size_t block) { return (n + block - 1) / block; }

// The body force on disk k (gravity, drag, external force) [N], and its drag power [W/m].
struct BodyForce {
  double gx, gy, drag;
  double Apply(const Particles& p, std::size_t k, double* fx, double* fy) const {
    const double m = p.inv_mass[k] > 0 ? p.mass[k] : 0.0;
    *fx = p.ext_fx[k] + m * (gx - drag * p.vx[k]);
    *fy = p.ext_fy[k] + m * (gy - drag * p.vy[k]);
    return drag * m * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]);
  }
};
}  // namespace

void World::SetThreads(int threads) {
  threads = std::max(1, threads);
  if (threads == this->threads()) return;
  team_ = threads > 1 ? std::make_unique<ThreadTeam>(threads) : nullptr;
  plan_.stale = true;
}

// ClearForces + body forces + ContactForces; updates the "power of this evaluation" members and
// the friction ledger.
void World::EvaluateForces() {
  if (team_) {
    EvaluateForcesThreaded(false);
    return;
  }
  const std::size_t n = particles_.size();
  block_drag_.resize(BlockCount(n, kDiskBlock));
  InitDiskForces(0, n);
  double drag_power = 0.0;
  if (!ContactsOnly()) {
    for (double part : block_drag_) drag_power += part;
  }
  const std::size_t nc = pairs_.size(), nb = BlockCount(nc, kContactBlock);
  block_visc_.resize(nb);
  block_fric_.resize(nb);
  PairBlocks(0, nb, kScatter);
  double visc_walls = 0, fric_walls = 0;
  wall_kernel_(this, 0, wall_contacts_.size(), false, &visc_walls, &fric_walls);
  FinishEvaluation(drag_power, visc_walls, fric_walls);
}

// The same arithmetic in the same order as EvaluateForces, shared by the team in two phases
// (team_plan.h): first each member sets its disks' body forces and computes its part of the
// shared contact blocks and its disks' wall contacts into slots; then each member adds the
// shared slots of its disks, computes its body of contacts straight into its disks' forces, adds
// its disks' wall slots in list order and, with `correct`, corrects its disks at once
// (Integrator::CorrectDisks; the walls are corrected by the caller), and the last member adds up
// the walls' forces and energy terms in list order.
void World::EvaluateForcesThreaded(bool correct) {
  const std::size_t n = particles_.size(), nc = pairs_.size();
  const int members = team_->size();
  if (!plan_.Fits(n, members)) {
    plan_.Build(pairs_, wall_contacts_, n, members, kContactBlock, kWallCandidateCost);
    slots_.pair.resize(plan_.slot_count);
    slots_.wall.resize(wall_contacts_.size());
  }
  const std::size_t nb = BlockCount(nc, kContactBlock), nd = BlockCount(n, kDiskBlock);
  block_visc_.resize(nb);
  block_fric_.resize(nb);
  block_drag_.resize(nd);
  Particles& p = particles_;
  const bool contacts_only = ContactsOnly();
  double visc_walls = 0, fric_walls = 0;
  auto first = [&](int t) {
    const std::size_t d0 = plan_.disk_bound[t], d1 = plan_.disk_bound[t + 1];
    InitDiskForces(d0, d1);
    for (std::size_t q = plan_.first_bound[t]; q < plan_.first_bound[t + 1]; ++q) {
      const auto [b, slot] = plan_.shared_blocks[q];
      PairBlocks(b, b + 1, slot);
    }
    const auto [w0, w1] = plan_.wall_compute[t];
    double deferred_visc = 0, deferred_fric = 0;  // stay 0: the sums go to the slots
    wall_kernel_(this, w0, w1, true, &deferred_visc, &deferred_fric);
  };
  team_->Run(first);

  const double dt = def_.time_step;
  auto second = [&](int t) {
    const std::size_t d0 = plan_.disk_bound[t], d1 = plan_.disk_bound[t + 1];
    const internal::BlockRange own = plan_.body[t];
    const auto run_body = [&] { PairBlocks(own.begin, own.end, kScatter); };
    bool body_done = own.empty();
    for (const auto& [b, slot] : plan_.shared_blocks) {  // in list order
      const std::size_t c0 = b * kContactBlock, c1 = std::min(nc, (b + 1) * kContactBlock);
      if (!body_done && b >= own.end) {
        run_body();
        body_done = true;
      }
      if (pairs_.i[c0] >= d1) break;  // from here on i >= d1 and j > i: none of ours
      internal::AddPairSlots(pairs_, slots_.pair.data(), c0, c1, slot, d0, d1, p.fx.data(),
                             p.fy.data(), p.torque.data());
    }
    if (!body_done) run_body();
    const auto [w0, w1] = plan_.wall_range[t];
    internal::AddWallSlots(wall_contacts_, slots_.wall.data(), w0, w1, d0, d1, p.fx.data(),
                           p.fy.data(), p.torque.data());
    if (correct) integrator_.CorrectDisks(dt, &p, d0, d1);
    if (t == members - 1) {
      internal::AddWallSums(wall_contacts_, slots_.wall.data(), &walls_, &visc_walls, &fric_walls);
    }
  };
  team_->Run(second);
  double drag_power = 0.0;
  if (!contacts_only) {
    for (double part : block_drag_) drag_power += part;
  }
  FinishEvaluation(drag_power, visc_walls, fric_walls);
}

bool World::ContactsOnly() const {
  return def_.gravity.x == 0.0 && def_.gravity.y == 0.0 && def_.global_damping == 0.0 &&
         !has_external_;
}

// The drag power of each disk block is summed, in disk order, by the caller whose range holds the
// block's first disk (reading the block's disks beyond d1); disks of [d0, d1) in a block begun
// below d0 get their force all the same.
void World::InitDiskForces(std::size_t d0, std::size_t d1) {
  Particles& p = particles_;
  std::fill(p.torque.begin() + d0, p.torque.begin() + d1, 0.0);
  if (ContactsOnly()) {
    std::fill(p.fx.begin() + d0, p.fx.begin() + d1, 0.0);
    std::fill(p.fy.begin() + d0, p.fy.begin() + d1, 0.0);
    return;
  }
  const BodyForce body{def_.gravity.x, def_.gravity.y, def_.global_damping};
  const std::size_t n = p.size();
  const std::size_t b0 = BlockCount(d0, kDiskBlock), b1 = BlockCount(d1, kDiskBlock);
  for (std::size_t k = d0; k < std::min(d1, b0 * kDiskBlock); ++k) {
    body.Apply(p, k, &p.fx[k], &p.fy[k]);
  }
  for (std::size_t b = b0; b < b1; ++b) {
    double part = 0.0, fx_other, fy_other;
    for (std::size_t k = b * kDiskBlock; k < std::min(n, (b + 1) * kDiskBlock); ++k) {
      part += k < d1 ? body.Apply(p, k, &p.fx[k], &p.fy[k])
                     : body.Apply(p, k, &fx_other, &fy_other);
    }
    block_drag_[b] = part;
  }
}

void World::PairBlocks(std::size_t b0, std::size_t b1, std::size_t slot) {
  const std::size_t nc = pairs_.size();
  for (std::size_t b = b0; b < b1; ++b) {
    const std::size_t c0 = b * kContactBlock, c1 = std::min(nc, (b + 1) * kContactBlock);
    pair_kernel_(this, c0, c1, slot == kScatter ? kScatter : slot + (c0 - b0 * kContactBlock),
                 &block_visc_[b], &block_fric_[b]);
  }
}

void World::FinishEvaluation(double drag_power, double visc_walls, double fric_walls) {
  double visc_pairs = 0, fric_pairs = 0;
  for (std::size_t b = 0; b < block_visc_.size(); ++b) {
    visc_pairs += block_visc_[b];
    fric_pairs += block_fric_[b];
  }
  double dashpots = 0.0;
  for (const Wall& w : walls_) {
    if (w.motion == WallMotion::kMobile) dashpots += w.damping * w.v * w.v;
  }
  power_viscous_contacts_ = visc_pairs;
  power_viscous_walls_ = visc_walls;
  power_wall_dashpots_ = dashpots;
  power_drag_ = drag_power;
  ledger_.friction += fric_pairs + fric_walls;
}

void World::SortSpatially() {
  double r_max = 0.0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  // The neighbour grid's cell (neighbor_search.cc): one cell holds a disk and its contacts.
  const std::vector<std::uint32_t> order =
      internal::CellOrder(particles_, 2.0 * r_max + def_.skin);
  if (order.empty()) return;  // already in order
  internal::PermuteParticles(order, &particles_);
  for (auto* a : integrator_.StateArrays()) internal::Permute(order, a);
  if (has_external_) {  // the step's start positions, for the external work
    internal::Permute(order, &x_old_);
    internal::Permute(order, &y_old_);
  }
  std::vector<std::uint32_t> new_of_old(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_of_old[order[k]] = static_cast<std::uint32_t>(k);
  internal::RelabelContacts(new_of_old, true, &pairs_);
  internal::RelabelContacts(new_of_old, false, &wall_contacts_);
  plan_.stale = true;
}

void World::SetTimeStep(double dt) {
  if (!(std::isfinite(dt) && dt > 0)) {
    throw InputError(
        {"World::SetTimeStep: time step must be finite and > 0, got " + std::to_string(dt)});
  }
  def_.time_step = dt;
}

void World::SetIntegrator(IntegratorType type) {
  def_.integrator = type;
  integrator_.SwitchTo(type, particles_.size(), &walls_);
}

void World::SetFrictionCoefficient(double mu) {
  if (!def_.contact.HasFriction() || !(std::isfinite(mu) && mu > 0)) {
    throw InputError({"World::SetFrictionCoefficient: mu must be finite and > 0 in a world built "
                      "with friction, got " + std::to_string(mu)});
  }
  def_.contact.friction_coefficient = mu;
}

void World::SetWallMotion(std::size_t k, WallMotion motion) {
  if (k >= walls_.size() || motion == WallMotion::kFixed || !(walls_[k].mass > 0)) {
    throw InputError({"World::SetWallMotion: wall " + std::to_string(k) +
                      " cannot be switched (only a wall built mobile switches between mobile "
                      "and prescribed)"});
  }
  Wall& w = walls_[k];
  if (w.motion == motion) return;
  w.motion = motion;
  for (double& d : w.deriv) d = 0.0;
  w.v_half = w.v;
}

void World::Step() {
  const double dt = def_.time_step;
  // Boundary-work bookkeeping needs the wall state at the start of the step.
  double wall_s_old[8], wall_f_old[8];
  std::vector<double> s_old_big, f_old_big;
  double* s_old = wall_s_old;
  double* f_old = wall_f_old;
  if (walls_.size() > 8) {
    s_old_big.resize(walls_.size());
    f_old_big.resize(walls_.size());
    s_old = s_old_big.data();
    f_old = f_old_big.data();
  }
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    s_old[k] = walls_[k].s;
    f_old[k] = walls_[k].particle_force;
  }
  if (has_external_) {
    x_old_ = particles_.x;
    y_old_ = particles_.y;
  }
  const double p_visc_c = power_viscous_contacts_, p_visc_w = power_viscous_walls_,
               p_dash = power_wall_dashpots_, p_drag = power_drag_;

  // 1. Predict (Gear: Taylor; Verlet: kick + drift), and the largest displacement of a disk.
  double max2 = 0.0;
  if (team_) {
    const int members = team_->size();
    member_max2_.assign(static_cast<std::size_t>(members), 0.0);
    const bool planned = plan_.Fits(particles_.size(), members);
    auto predict = [&](int t) {
      // Each member's own disks (the plan of the last evaluation; any split before the first).
      const auto [k0, k1] =
          planned ? std::pair{plan_.disk_bound[t], plan_.disk_bound[t + 1]}
                  : ThreadTeam::Share(particles_.size(), t, members);
      integrator_.PredictDisks(dt, &particles_, k0, k1);
      member_max2_[static_cast<std::size_t>(t)] = neighbors_.MaxDisplacement2(particles_, k0, k1);
    };
    team_->Run(predict);
    for (double m : member_max2_) max2 = std::max(max2, m);  // a maximum: exact in any order
  } else {
    integrator_.PredictDisks(dt, &particles_, 0, particles_.size());
    max2 = neighbors_.MaxDisplacement2(particles_, 0, particles_.size());
  }
  integrator_.PredictWalls(dt, &walls_);
  // 2. Neighbour list, only when some disk or wall may have used up the skin.
  if (neighbors_.NeedsRebuild(max2, walls_)) {
    if (def_.spatial_sort) SortSpatially();
    RebuildNeighbours();
    plan_.stale = true;
  }
  // 3-5. Forces at the predicted state (tangential springs advance here, once), then correct
  // disks and mobile walls (a team corrects each disk as soon as its force is summed).
  if (team_) {
    EvaluateForcesThreaded(true);
  } else {
    EvaluateForces();
    integrator_.CorrectDisks(dt, &particles_, 0, particles_.size());
  }
  integrator_.CorrectWalls(dt, &walls_);

  // 6. Energy ledger (energy.h).
  const double half = 0.5 * dt;
  ledger_.viscous_contacts += half * (p_visc_c + power_viscous_contacts_);
  ledger_.viscous_walls += half * (p_visc_w + power_viscous_walls_);
  ledger_.wall_dashpots += half * (p_dash + power_wall_dashpots_);
  ledger_.drag += half * (p_drag + power_drag_);
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const Wall& w = walls_[k];
    if (w.motion == WallMotion::kMobile) {
      ledger_.boundary_work += w.applied_force * (w.s - s_old[k]);
    } else if (w.motion == WallMotion::kPrescribed) {
      ledger_.boundary_work += 0.5 * (f_old[k] + w.particle_force) * (w.s - s_old[k]);
    }
  }
  if (has_external_) {
    const Particles& p = particles_;
    double work = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      work += p.ext_fx[k] * (p.x[k] - x_old_[k]) + p.ext_fy[k] * (p.y[k] - y_old_[k]);
    }
    ledger_.external_work += work;
  }
  time_ += dt;
  ++step_;
}

void World::RebuildNeighbours() {
  const ContactModel& c = def_.contact;
  const bool rolling = c.HasRolling(), wall_rolling = c.HasWallRolling();
  std::vector<std::uint64_t> pair_keys, wall_keys;
  if (rolling) pair_keys = pairs_.key;
  if (wall_rolling) wall_keys = wall_contacts_.key;
  std::vector<double> pair_theta = std::move(pairs_.rolling);
  std::vector<double> wall_theta = std::move(wall_contacts_.rolling);
  neighbors_.Rebuild(
      particles_, walls_, c.HasFriction(), c.HasWallFriction(), &pairs_, &wall_contacts_);
  if (rolling) CarryOverHistory(pair_keys, pair_theta, pairs_.key, &pairs_.rolling);
  if (wall_rolling) {
    CarryOverHistory(wall_keys, wall_theta, wall_contacts_.key, &wall_contacts_.rolling);
  }
}

double World::WallLength(std::size_t k) const {
  if (walls_.size() < 4) return std::numeric_limits<double>::quiet_NaN();
  const auto is = [&](std::size_t w, double nx, double ny) {
    return walls_[w].normal.x == nx && walls_[w].normal.y == ny;
  };
  if (!(is(0, 1, 0) && is(1, -1, 0) && is(2, 0, 1) && is(3, 0, -1))) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (k == 0 || k == 1) return -walls_[3].s - walls_[2].s;
  if (k == 2 || k == 3) return -walls_[1].s - walls_[0].s;
  return std::numeric_limits<double>::quiet_NaN();
}

void World::SetExternalForce(std::size_t slot, Vec2 force) {
  particles_.ext_fx[slot] = force.x;
  particles_.ext_fy[slot] = force.y;
  has_external_ = true;
}

HealthReport World::CheckHealth(double max_overlap_ratio) const {
  HealthReport h;
  const Particles& p = particles_;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k]) || !std::isfinite(p.vx[k]) ||
        !std::isfinite(p.vy[k]) || !std::isfinite(p.omega[k])) {
      h.ok = false;
      h.message = "particle " + std::to_string(p.id[k]) +
                  ": non-finite position or velocity at step " + std::to_string(step_) +
                  " (time step too large?)";
      return h;
    }
  }
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    if (!std::isfinite(walls_[k].s) || !std::isfinite(walls_[k].v)) {
      h.ok = false;
      h.message = "wall " + std::to_string(k) + ": non-finite position or velocity";
      return h;
    }
  }
  ForEachContact([&](const ContactInfo& c) {
    const double r = c.with_wall ? p.radius[c.i] : std::min(p.radius[c.i], p.radius[c.j]);
    h.max_overlap_ratio = std::max(h.max_overlap_ratio, c.overlap / r);
  });
  if (h.max_overlap_ratio > max_overlap_ratio) {
    h.ok = false;
    std::ostringstream m;
    m << "overlap " << h.max_overlap_ratio << " x radius exceeds " << max_overlap_ratio
      << " at step " << step_;
    h.message = m.str();
  }
  return h;
}

namespace {
// The overlap of pair candidate q, with the reciprocals the kernel reads (stored per disk and per
// contact), so that a law evaluated here gives the kernel's value to the bit.
PairOverlap KernelOverlap(
    const Particles& p, const ContactList& cl, std::size_t q, double delta, double d) {
  const std::uint32_t i = cl.i[q], j = cl.j[q];
  const LensSagittas s = ComputeSagittas(p.radius[i], p.radius[j], delta, d);
  return {p.radius[i],
          p.radius[j],
          p.inv_radius[i],
          p.inv_radius[j],
          cl.inv_contact_length[q],
          delta,
          s.s_i,
          s.s_j};
}
}  // namespace

StoredEnergy World::Stored() const {
  StoredEnergy e;
  const Particles& p = particles_;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.inv_mass[k] > 0) {
      e.kinetic_translational += 0.5 * p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]);
      e.gravitational -= p.mass[k] * (def_.gravity.x * p.x[k] + def_.gravity.y * p.y[k]);
    }
    if (p.inv_inertia[k] > 0)
      e.kinetic_rotational += 0.5 * p.omega[k] * p.omega[k] / p.inv_inertia[k];
  }
  for (const Wall& w : walls_) {
    if (w.motion == WallMotion::kMobile) e.wall_kinetic += 0.5 * w.mass * w.v * w.v;
  }
  const ContactModel& c = def_.contact;
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    const std::uint32_t i = pairs_.i[q], j = pairs_.j[q];
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
    const double d = std::sqrt(dx * dx + dy * dy), delta = p.radius[i] + p.radius[j] - d;
    if (delta > 0) {
      e.normal_elastic +=
          ElasticEnergy(c.normal_law, c.normal_stiffness, KernelOverlap(p, pairs_, q, delta, d));
    }
    if (!pairs_.xi.empty()) {
      e.tangential_elastic += SpringEnergy(c.tangential_stiffness, pairs_.xi[q]);
    }
    if (!pairs_.rolling.empty()) {
      e.rolling_elastic += RollingResistance::Energy(
          RollingResistance::Stiffness(c.tangential_stiffness,
                                       RollingResistance::Radius(p.radius[i], p.radius[j])),
          pairs_.rolling[q]);
    }
  }
  for (std::size_t q = 0; q < wall_contacts_.size(); ++q) {
    const std::uint32_t i = wall_contacts_.i[q];
    const Wall& w = walls_[wall_contacts_.j[q]];
    const double delta = p.radius[i] - (p.x[i] * w.normal.x + p.y[i] * w.normal.y - w.s);
    if (delta > 0) e.wall_elastic += LinearSpring::Energy(c.normal_stiffness, delta);  // Eq. 9
    if (!wall_contacts_.xi.empty()) {
      e.tangential_elastic += SpringEnergy(c.tangential_stiffness, wall_contacts_.xi[q]);
    }
    if (!wall_contacts_.rolling.empty()) {  // R_r = R_i on a wall (rolling_law.h)
      e.rolling_elastic += RollingResistance::Energy(
          RollingResistance::Stiffness(c.tangential_stiffness, p.radius[i]),
          wall_contacts_.rolling[q]);
    }
  }
  return e;
}

namespace {
// |f_t^e| / (mu f_n^e) in [0, 1], f_t^e = alpha k_t xi the elastic force the contact transmits
// (tangential_law.h); 1 for a contact at the cap.
double Mobilised(const ContactInfo& info, double k_t, double mu, double alpha) {
  if (info.sliding) return 1.0;
  return std::min(1.0, alpha * k_t * std::abs(info.tangential_displacement) /
                           (mu * info.elastic_normal_force));
}

// Forces and spring of the last evaluation, from the contact record q.
void CopyRecord(const ContactList& cl,
                std::size_t q,
                double k_t,
                double mu,
                double alpha,
                ContactInfo* info) {
  info->normal_force = cl.normal_force[q];
  info->tangential_force = cl.tangential_force[q];
  info->sliding = cl.sliding[q] != 0;
  if (!cl.xi.empty()) {
    info->tangential_displacement = cl.xi[q];
    info->mobilised = Mobilised(*info, k_t, mu, alpha);
  }
}
}  // namespace

void World::ForEachContact(const std::function<void(const ContactInfo&)>& visit) const {
  const Particles& p = particles_;
  const ContactModel& c = def_.contact;
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    const std::uint32_t i = pairs_.i[q], j = pairs_.j[q];
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double r_i = p.radius[i], r_j = p.radius[j], delta = r_i + r_j - d;
    if (delta <= 0) continue;
    ContactInfo info;
    info.i = i;
    info.j = j;
    info.id_i = p.id[i];
    info.id_j = p.id[j];
    info.normal = {dx / d, dy / d};
    const PairOverlap o = KernelOverlap(p, pairs_, q, delta, d);
    const double l_i = r_i - o.s_i, l_j = r_j - o.s_j;
    const TangentialArms arm = PairArms(c.tangential_law, r_i, r_j, l_i, l_j, d);
    // The point where the contact force f_n n + alpha f_t t gives the kernel's torques -a f_t:
    // at a / alpha from each centre (the chord midpoint for Cundall-Strack).
    info.branch_i = -(arm.a_i / arm.alpha) * info.normal;
    info.branch_j = (arm.a_j / arm.alpha) * info.normal;
    info.point = Vec2{p.x[i], p.y[i]} + info.branch_i;
    info.overlap = delta;
    info.elastic_normal_force = ElasticForce(c.normal_law, c.normal_stiffness, o);
    CopyRecord(pairs_, q, c.tangential_stiffness, c.friction_coefficient, arm.alpha, &info);
    visit(info);
  }
  for (std::size_t q = 0; q < wall_contacts_.size(); ++q) {
    const std::uint32_t i = wall_contacts_.i[q];
    const Wall& w = walls_[wall_contacts_.j[q]];
    const double gap = p.x[i] * w.normal.x + p.y[i] * w.normal.y - w.s;
    const double delta = p.radius[i] - gap;
    if (delta <= 0) continue;
    ContactInfo info;
    info.with_wall = true;
    info.i = i;
    info.j = wall_contacts_.j[q];
    info.id_i = p.id[i];
    info.id_j = info.j;
    info.normal = w.normal;
    // Where the tangential force acts (tangential_law.h): on the wall plane for Cundall-Strack.
    info.branch_i = -WallArm(c.tangential_law, p.radius[i], gap) * w.normal;
    info.point = Vec2{p.x[i], p.y[i]} + info.branch_i;
    info.overlap = delta;
    info.elastic_normal_force = LinearSpring::Force(c.normal_stiffness, delta);  // Eq. 9
    CopyRecord(wall_contacts_, q, c.tangential_stiffness, c.wall_friction_coefficient, 1.0, &info);
    visit(info);
  }
}

namespace {
template <typename... V>
std::size_t Capacities(const V&... v) {
  return ((v.capacity() * sizeof(typename V::value_type)) + ... + 0);
}
std::size_t ListBytes(const ContactList& l) {
  return Capacities(l.key, l.i, l.j, l.xi, l.rolling, l.reduced_mass, l.inv_contact_length, l.normal_force,
                    l.tangential_force, l.sliding);
}
}  // namespace

std::size_t World::MemoryBytes() const {
  const Particles& p = particles_;
  std::size_t b = Capacities(p.id, p.x, p.y, p.angle, p.vx, p.vy, p.omega, p.fx, p.fy, p.torque,
                             p.radius, p.inv_radius, p.mass, p.inv_mass, p.inv_inertia, p.ext_fx,
                             p.ext_fy);
  for (const auto* a : integrator_.StateArrays()) b += Capacities(*a);
  b += neighbors_.Bytes() + ListBytes(pairs_) + ListBytes(wall_contacts_);
  b += Capacities(x_old_, y_old_, block_visc_, block_fric_, block_drag_, member_max2_);
  b += Capacities(slots_.pair, slots_.wall);
  return b + plan_.Bytes();
}

std::vector<ContactInfo> World::Contacts() const {
  std::vector<ContactInfo> out;
  ForEachContact([&](const ContactInfo& c) { out.push_back(c); });
  return out;
}

}  // namespace dem
