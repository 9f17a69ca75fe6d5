// dem/world.h
// The DEM engine: disks, walls, contacts and the time step (paper Sec. II).
//
// Build a scene (N disks in a box with two stress-controlled walls):
//
//   dem::WorldDef def;                       // contact model, integrator, dt, skin, density
//   def.contact.normal_law = dem::NormalLaw::kOverlapArea;
//   def.time_step = 0.02 * dem::CharacteristicTime(mean_mass, def.contact.normal_stiffness);
//   std::vector<dem::WallDef> walls = dem::BoxWalls(0, Lx, 0, Ly);   // left right bottom top
//   walls[1].motion = walls[3].motion = dem::WallMotion::kMobile;     // right and top
//   walls[1].mass = walls[3].mass = M;  walls[1].damping = walls[3].damping = c;
//   dem::World world(def, particle_defs, walls);
//   for (...) {
//     world.SetAppliedForce(3, p0 * world.WallLength(3));   // stress x current length
//     world.Step();
//   }
//   world.wall(3).s, world.wall(3).v, world.WallForce(3);  world.Stored(), world.ledger();
//
// Step() stages (one function, read top to bottom in world.cc):
//   Predict -> [Rebuild neighbours if the skin is used up] -> ClearForces (+ gravity, drag,
//   external) -> ContactForces (pairs, walls; tangential history advances exactly once) ->
//   Correct (disks and mobile walls) -> energy ledger -> time += dt.
// With WorldDef::threads > 1 the loops over disks and contacts are shared by a ThreadTeam, with
// the same arithmetic in the same order (team_plan.h): the state after any number of steps is
// bit-identical for any number of threads.
//
// Forces, wall forces and contact records reported between steps are those of the last force
// evaluation (for Gear-5: at the predicted state of the step just taken).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact_list.h"
#include "dem/contact_model.h"
#include "dem/energy.h"
#include "dem/integrator.h"
#include "dem/neighbor_search.h"
#include "dem/particles.h"
#include "dem/simd.h"
#include "dem/team_plan.h"
#include "dem/thread_team.h"
#include "dem/vec2.h"
#include "dem/walls.h"

namespace dem {

struct WorldDef {
  ContactModel contact;
  IntegratorType integrator = IntegratorType::kGear5;
  double gear_c0 = kGearC0Standard;  // Gear corrector c0: 3/16 or 3/20 (integrator.h)
  double time_step = 0.0;            // dt [s], > 0; check it with stability.h
  double skin = 0.0;                 // Verlet skin [m], > 0; ~0.1-0.4 of the mean radius
  double density = 1.0;              // default mass per area of the disks [kg/m^2], > 0
  Vec2 gravity;                      // [m/s^2]; the paper uses none
  // Global viscous drag f = -global_damping m v on every disk [1/s], >= 0 (translation only).
  double global_damping = 0.0;
  // Threads of one Step() [-], >= 1. Results are bit-identical for any value (world.cc).
  int threads = 1;
  // Re-sort the disks' storage in the order of their cells, row by row, at every neighbour-list
  // rebuild (spatial_sort.h), so that neighbours are close in memory: faster when the storage order is
  // not spatial (a random insertion, a long run's drift). Off by default: on, the contacts are
  // summed in storage order instead of id order, so a run differs from the unsorted one in the
  // last bits (still deterministic, and bit-identical for any number of threads). With it, slots
  // move at rebuilds: read a disk's identity from particles().id, never assume slot == id; a
  // sorted world has no checkpoint (Save and Restore refuse it). docs/engine.md.
  bool spatial_sort = false;

  void Validate(std::vector<std::string>* diagnostics) const;
};

// Four axis-aligned walls of the box [x0, x1] x [y0, y1], fixed, in the order
// left (n = +x), right (n = -x), bottom (n = +y), top (n = -y). For a wall with inward normal n,
// s = x.n on its plane, so the right wall has s = -x1 and the top wall s = -y1.
std::vector<WallDef> BoxWalls(double x0, double x1, double y0, double y1);

// One contact, as reported by World::ForEachContact.
struct ContactInfo {
  bool with_wall = false;
  std::uint32_t i = 0, j = 0;            // disk slots; j is the wall index when with_wall
  std::uint32_t id_i = 0, id_j = 0;      // stable ids (id_j = wall index for walls)
  Vec2 normal;                           // n, from j to i (for walls: the inward wall normal)
  Vec2 point;                            // contact point: chord midpoint (wall: on the wall plane)
  Vec2 branch_i, branch_j;               // centre -> contact point (branch_j = 0 for walls)
  double overlap = 0.0;                  // delta [m]
  double normal_force = 0.0;             // total f_n on i along n, >= 0 [N]
  double elastic_normal_force = 0.0;     // f_n^e at the current positions [N]
  double tangential_force = 0.0;         // total f_t on i along t = perp(n) [N]
  double tangential_displacement = 0.0;  // xi [m] (0 without friction)
  bool sliding = false;                  // |f_t^e| = mu f_n^e in the last evaluation
  // |f_t^e| / (mu f_n^e) in [0, 1] ("mobilised friction"); 0 when frictionless.
  double mobilised = 0.0;
  Vec2 Force() const { return normal_force * normal + tangential_force * Perp(normal); }
};

// Result of World::CheckHealth (numerical failures are reported at stage boundaries, never
// thrown from inside Step()).
struct HealthReport {
  bool ok = true;
  std::string message;             // first problem found, empty when ok
  double max_overlap_ratio = 0.0;  // max delta / min(R_i, R_j) over touching contacts [-]
};

class World {
 public:
  // Validates the definition (throws InputError listing every problem) and performs the initial
  // force evaluation so that the integrators start from consistent accelerations.
  World(const WorldDef& def,
        const std::vector<ParticleDef>& particles,
        const std::vector<WallDef>& walls);

  void Step();
  void Run(std::int64_t steps) {
    for (std::int64_t k = 0; k < steps; ++k) Step();
  }

  // --- state
  double time() const { return time_; }  // [s]
  // Changes the time step [s] from the next step on (a protocol stage with its own dt). The
  // state needs no conversion: both integrators keep unscaled derivatives. Check the new value
  // with stability.h; throws InputError unless finite and > 0.
  void SetTimeStep(double dt);
  // Changes the integrator from the next step on (Integrator::SwitchTo: the state carries
  // over). Check the time step against the new scheme's limit with stability.h.
  void SetIntegrator(IntegratorType type);
  IntegratorType integrator() const { return def_.integrator; }
  double time_step() const { return def_.time_step; }  // [s]
  // Changes the Coulomb coefficient mu of disk-disk contacts (Eq. 5) from the next step on: a
  // sample prepared at one friction and tested at another (paper Sec. VI: samples of a stated
  // solid fraction). The stored tangential springs are kept; those above the new cap are cut to
  // it at the next force evaluation (Eq. 5). Friction cannot be switched on or off (the kernels
  // are chosen at construction): throws InputError unless mu is finite and > 0 and the world
  // was built with friction.
  void SetFrictionCoefficient(double mu);
  // Threads of the next steps (>= 1; values < 1 mean 1); results do not depend on it.
  void SetThreads(int threads);
  int threads() const { return team_ ? team_->size() : 1; }
  std::int64_t step_count() const { return step_; }
  const WorldDef& def() const { return def_; }
  const Particles& particles() const { return particles_; }
  std::size_t num_particles() const { return particles_.size(); }

  // --- walls
  std::size_t num_walls() const { return walls_.size(); }
  const Wall& wall(std::size_t k) const { return walls_[k]; }
  double WallPosition(std::size_t k) const { return walls_[k].s; }  // s [m]
  double WallVelocity(std::size_t k) const { return walls_[k].v; }  // s' [m/s]
  // F_particles: force the disks exert on wall k, positive outwards (compression) [N].
  double WallForce(std::size_t k) const { return walls_[k].particle_force; }
  // F_applied of a mobile wall [N], held constant over the next step(s) (walls.h for the sign).
  void SetAppliedForce(std::size_t k, double force) { walls_[k].applied_force = force; }
  // Velocity of a prescribed wall [m/s].
  void SetWallVelocity(std::size_t k, double velocity) { walls_[k].v = velocity; }
  // Switches wall k between kMobile and kPrescribed from the next step on (a strain-controlled
  // stage holds a stress-controlled wall at a velocity, then lets it go). The wall must have
  // been built mobile (it keeps its mass and dashpot). Its position and velocity carry over; the
  // higher derivatives (Gear) and the acceleration (Verlet) are zeroed, and the first corrector
  // of a mobile wall recomputes its acceleration from the forces. The motion is part of the
  // checkpoint's fingerprint: set it as at Save() before Restore(). Throws InputError otherwise.
  void SetWallMotion(std::size_t k, WallMotion motion);
  // Length of the segment of wall k inside the box formed by the other walls of BoxWalls()
  // (axis-aligned walls only; for walls 0..3 in BoxWalls order) [m].
  double WallLength(std::size_t k) const;

  // --- per-particle external force [N], constant until changed; its work is in the ledger.
  void SetExternalForce(std::size_t slot, Vec2 force);

  // --- health: non-finite state, or an overlap above max_overlap_ratio x the smaller radius
  // (the contact laws lose meaning there; the paper's regime is delta/R ~ 1e-5 ... 1e-2).
  HealthReport CheckHealth(double max_overlap_ratio = 0.5) const;

  // --- energies
  const EnergyLedger& ledger() const { return ledger_; }
  StoredEnergy Stored() const;

  // --- contacts (touching ones only; candidates within the skin that do not touch are skipped)
  void ForEachContact(const std::function<void(const ContactInfo&)>& visit) const;
  std::vector<ContactInfo> Contacts() const;
  const ContactList& pair_candidates() const { return pairs_; }
  const ContactList& wall_candidates() const { return wall_contacts_; }
  std::int64_t neighbor_rebuilds() const { return neighbors_.rebuild_count(); }
  // The pair kernel this World runs (simd.h): AVX-512, AVX2 or scalar, the same numbers each way.
  SimdPath simd_path() const { return simd_path_; }
  // Memory held by the engine's arrays (disks, integrator, neighbour search, contact lists and
  // the threaded step's slots; capacities, not sizes) [bytes].
  std::size_t MemoryBytes() const;

  // --- checkpoint (checkpoint.cc): the entire dynamic state, binary. Restore() requires a World
  // built from the same WorldDef, particles (count, radii, masses) and walls; it checks a
  // fingerprint of those and throws InputError on mismatch. Continuing a restored run is
  // bit-identical to the uninterrupted run.
  void Save(std::ostream& out) const;
  void Restore(std::istream& in);
  // 64-bit FNV-1a hash of the physical state (positions, velocities, Gear derivatives, walls,
  // non-zero tangential and rolling springs, time, step, ledger); independent of the skin.
  std::uint64_t StateHash() const;

 private:
  void EvaluateForces();
  // WorldDef::spatial_sort: puts the slots in cell order, with everything indexed by slot.
  void SortSpatially();
  // EvaluateForces shared by team_; with `correct`, each member then corrects its disks.
  void EvaluateForcesThreaded(bool correct);
  // The powers and the friction of this evaluation (the blocks' sums, in block order).
  void FinishEvaluation(double drag_power, double visc_walls, double fric_walls);
  // The pair kernel over contact blocks [b0, b1), each block's energy terms into its own sums:
  // into the disks (slot == kScatter) or into the pair slots from `slot` on.
  void PairBlocks(std::size_t b0, std::size_t b1, std::size_t slot);
  // No body force at all (gravity, drag, external force): the disks' forces start from 0.
  bool ContactsOnly() const;
  // Sets the body forces (or 0) and zero torques of disks [d0, d1) and the drag power of the disk
  // blocks begun in [d0, d1) into block_drag_ (sized by the caller).
  void InitDiskForces(std::size_t d0, std::size_t d1);
  std::uint64_t ConfigFingerprint() const;

  WorldDef def_;
  Particles particles_;
  std::vector<Wall> walls_;
  Integrator integrator_;
  NeighborSearch neighbors_;
  ContactList pairs_, wall_contacts_;
  EnergyLedger ledger_;
  double time_ = 0.0;
  std::int64_t step_ = 0;
  bool has_external_ = false;
  // Powers of the previous force evaluation (trapezoidal ledger) [W/m].
  double power_viscous_contacts_ = 0.0, power_viscous_walls_ = 0.0, power_wall_dashpots_ = 0.0,
         power_drag_ = 0.0;
  // Scratch for the step.
  std::vector<double> x_old_, y_old_;
  // Per-block energy sums of one evaluation (viscous power and friction of the pair blocks,
  // drag power of the disk blocks), added in block order; per-member maxima of the displacement.
  std::vector<double> block_visc_, block_fric_, block_drag_, member_max2_;
  // Threaded steps: the team (null for one thread), who does what, and the shared contacts'
  // forces.
  std::unique_ptr<ThreadTeam> team_;
  internal::ForceSlots slots_;
  internal::TeamPlan plan_;

  // The kernels over contacts [begin, end) of the list: into the disks' sums (slot ==
  // kScatter), or into slots_ from pair slot `slot` on (the wall kernel: to_slots, its sums
  // deferred to the slots); visc and fric receive the range's viscous power and friction.
  static constexpr std::size_t kScatter = static_cast<std::size_t>(-1);
  using PairKernel = void (*)(World*, std::size_t begin, std::size_t end, std::size_t slot,
                              double* visc, double* fric);
  using WallKernel = void (*)(World*, std::size_t begin, std::size_t end, bool to_slots,
                              double* visc, double* fric);
  PairKernel pair_kernel_ = nullptr;
  SimdPath simd_path_ = SimdPath::kScalar;
  WallKernel wall_kernel_ = nullptr;
  // Law: a normal law of contact_law.h; TLaw: a tangential law of tangential_law.h; R: with
  // rolling resistance (rolling_law.h).
  // S: the pair kernel's instruction set (simd.h), chosen at construction.
  template <typename Law, typename TLaw, bool F, bool D, bool R = false,
            SimdPath S = SimdPath::kScalar>
  static void PairKernelImpl(World* w, std::size_t begin, std::size_t end, std::size_t slot,
                             double* visc, double* fric);
  template <typename TLaw, bool F, bool D, bool R = false>
  static void WallKernelImpl(World* w, std::size_t begin, std::size_t end, bool to_slots,
                             double* visc, double* fric);
  // Rebuilds the neighbour lists and carries the rolling springs over (the tangential ones are
  // carried by NeighborSearch::Rebuild).
  void RebuildNeighbours();
};

}  // namespace dem
