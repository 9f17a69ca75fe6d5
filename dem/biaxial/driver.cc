#include "dem/biaxial/driver.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <type_traits>

#include "dem/biaxial/sample.h"
#include "dem/state_hash.h"

namespace biaxial {

// Per-cycle running sums (saved in checkpoints as plain bytes).
struct BiaxialTest::CycleAccumulator {
  dem::EnergyLedger ledger_start;
  double stored_start = 0;      // total stored energy at the cycle start [J]
  double area_start = 0;        // box area at the cycle start [m^2]
  double a_h = 0;               // running closed integral of q d gamma
  double q_prev = 0, gamma_prev = 0;
  double sigma1_error = 0;      // running max |sigma_1 / P0 - 1|
  double sigma1_sq = 0;         // running sum of (sigma_1 / P0 - 1)^2 over the steps
  double sliding_sum = 0;
  double sliding_count = 0;
  double eps1_peak = 0, eps2_peak = 0;  // strains where the measured sigma_2 peaked
  double sigma2_peak = -1e300;          // the largest measured sigma_2 so far in the cycle [P0]
};
// The running sums of the protocol cycle under way (saved in checkpoints as plain bytes).
struct BiaxialTest::ProtocolAccumulator {
  double sigma1_sum = 0;         // sum over the cycle's steps of the measured sigma_1 [P0]
  double sigma1_error = 0;       // running max |sigma_1 - sigma3| / sigma3
  double sigma2_peak = -1e300;   // the largest measured sigma_2 so far in the cycle [P0]
  double eps_peak = 0;           // eps_a where it peaked
  // Least-squares sums of the measured sigma_2 (y) against the commanded haversine shape
  // x = sin^2(pi t / t_pulse) over the pulse's steps: sigma_2 = c + a x (protocol_stage.h).
  double sx = 0, sxx = 0, sy = 0, sxy = 0;
  std::int64_t pulse_steps = 0;
};
static_assert(std::is_trivially_copyable_v<ProtocolCycle>);
static_assert(std::is_trivially_copyable_v<CycleRecord>);
static_assert(std::is_trivially_copyable_v<dem::EnergyLedger>);

namespace {

// Version 2: stage ends carry the preparation (friction, solid fraction, trials). The monotonic
// stages' state follows the world's, behind kMonotonicTag; a checkpoint written before they
// existed ends with the world (and has none), so it still resumes.
constexpr char kCheckpointMagic[8] = {'R', 'C', 'H', 'K', 'L', 'A', 'B', '2'};
constexpr std::uint32_t kMonotonicTag = 0x4f4e4f4d;  // "MONO"
// The protocol stages' state follows the monotonic block (none in an older checkpoint).
constexpr std::uint32_t kProtocolTag = 0x544f5250;  // "PROT"
static_assert(std::is_trivially_copyable_v<MonotonicPoint>);
// A wall that has moved this far (relative to the initial box) has run away.
constexpr double kRunawayShrink = 0.2;
constexpr double kRunawayGrow = 5.0;
constexpr double kMaxOverlapFraction = 0.5;
// Kinetic-energy growth under a constant load. Between two checks the energy balance (energy.h)
// bounds the kinetic energy: E_kin(now) <= E_kin(last) + E_elastic(last) + W(last -> now), W the
// work of the applied wall forces, because dissipation is >= 0 and the elastic energy >= 0. The
// balance closes to O(dt^2) (tests/dem/energy_balance_test.cc), so in a sound run the ratio of
// E_kin(now) to that bound is <= 1 up to ~1e-3; an integration instability grows the stiffest
// mode exponentially and crosses any factor within a few of its e-folding times. X = 2 leaves a
// wide margin against false alarms and costs only ln 2 e-foldings of delay.
constexpr double kKineticGrowthFactor = 2.0;

std::int64_t Steps(double duration_ts, double dt_ts) {
  const double n = duration_ts / dt_ts;
  // Validate() keeps every duration within the step budget; a count beyond it is never cast
  // (llround of 1e300 is undefined and used to give one step).
  if (!(n <= kMaxStageSteps)) {
    throw RunError("a stage duration of " + std::to_string(duration_ts) + " t_s is more than " +
                   std::to_string(kMaxStageSteps) + " time steps");
  }
  return std::max<std::int64_t>(1, std::llround(n));
}

// The steps of a monotonic stage: the wall's velocity rises linearly from 0 over `ramp` steps (a
// hundredth of the stage, even), and the stage lasts ramp / 2 steps longer than
// axial_strain / (strain_rate dt), so that the displacement is the same.
struct MonotonicSteps {
  std::int64_t ramp = 0, total = 0;
};
MonotonicSteps StepsOf(const StageDef& s, double dt) {
  const std::int64_t plain = Steps(s.axial_strain / s.strain_rate, dt);
  MonotonicSteps m;
  m.ramp = 2 * (plain / 200);
  m.total = plain + m.ramp / 2;
  return m;
}

// The steps of a protocol stage's pulse and rest (protocol_stage.h).
ProtocolSteps ProtocolStepsOf(const ProtocolStageDef& p, double dt) {
  return {Steps(p.pulse, dt), Steps(p.Rest(), dt)};
}

// All the steps of a protocol stage: per row a ramp and its cycles.
std::int64_t ProtocolTotalSteps(const ProtocolStageDef& p, double dt) {
  const ProtocolSteps st = ProtocolStepsOf(p, dt);
  std::int64_t n = 0;
  for (const ProtocolRowDef& r : p.rows) n += st.Ramp() + p.CyclesRun(r) * st.Cycle();
  return n;
}

// Where a protocol stage stands after `done` of its steps: the sequence number of the row the
// last step belongs to and the 1-based cycle of that row under way (0 in the ramp to the row's
// rest state, and before the first step).
struct ProtocolPosition {
  int sequence = 0;
  int cycle = 0;
};
ProtocolPosition ProtocolPositionAt(const ProtocolStageDef& p,
                                    const ProtocolSteps& st,
                                    std::int64_t done) {
  std::int64_t offset = 0;
  for (std::size_t r = 0; r < p.rows.size(); ++r) {
    const std::int64_t length = st.Ramp() + p.CyclesRun(p.rows[r]) * st.Cycle();
    if (done <= offset + length || r + 1 == p.rows.size()) {
      const std::int64_t k = done - offset - 1;  // the row's step just done (-1: none yet)
      return {p.rows[r].sequence,
              k < st.Ramp() ? 0 : static_cast<int>((k - st.Ramp()) / st.Cycle()) + 1};
    }
    offset += length;
  }
  return {};
}

template <typename T>
void Put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <typename T>
void Get(std::istream& in, T* v) {
  static_assert(std::is_trivially_copyable_v<T>);
  in.read(reinterpret_cast<char*>(v), sizeof(T));
  if (!in) throw std::runtime_error("checkpoint: truncated file");
}
void PutString(std::ostream& out, const std::string& s) {
  Put(out, static_cast<std::uint64_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}
std::string GetString(std::istream& in) {
  std::uint64_t n = 0;
  Get(in, &n);
  if (n > (1u << 20)) throw std::runtime_error("checkpoint: corrupt string");
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  if (!in) throw std::runtime_error("checkpoint: truncated file");
  return s;
}

}  // namespace

BiaxialTest::BiaxialTest(const BiaxialDef& def)
    : def_(def), acc_(new CycleAccumulator), proto_acc_(new ProtocolAccumulator) {
  const Sample sample = def.sample.particle_file.empty()
                            ? GenerateSample(def.sample, def.seed)
                            : ReadSampleFile(def.sample.particle_file);
  const double rho_area = def.sample.density * def.sample.thickness;  // [kg/m^2]
  // The mean radius of a file sample is its own mean.
  double mean_r = def.sample.mean_radius;
  if (!def.sample.particle_file.empty()) {
    mean_r = 0;
    for (const SampleDisk& d : sample.disks) mean_r += d.radius;
    mean_r /= static_cast<double>(sample.disks.size());
  }
  mean_mass_ = rho_area * M_PI * mean_r * mean_r;
  const MaterialDef& m = def.material;
  t_s_ = std::sqrt(mean_mass_ / m.kn);  // docs/design.md §1
  p0_ = def.p0_over_kn * m.kn;

  dem::WorldDef w;
  w.contact.normal_law = m.normal_law;
  w.contact.normal_stiffness = m.kn;
  w.contact.tangential_stiffness = m.kt_over_kn * m.kn;
  w.contact.friction_coefficient = m.friction;
  w.contact.rolling_friction = m.rolling_friction;
  w.contact.tangential_law = (m.friction > 0 && m.kt_over_kn > 0)
                                 ? m.tangential_law
                                 : dem::TangentialLaw::kNone;
  // Eq. 8 / Eq. 9 damping rates from the damping times in units of t_s (0 = none).
  auto rate = [&](double time_ts) { return time_ts > 0 ? 1.0 / (time_ts * t_s_) : 0.0; };
  w.contact.normal_damping = rate(m.normal_damping_time);
  w.contact.tangential_damping = rate(m.tangential_damping_time);
  w.contact.wall_damping = rate(m.wall_damping_time);
  w.integrator = def.numerics.integrator;
  w.time_step = def.numerics.dt * t_s_;
  w.skin = def.numerics.skin * mean_r;
  w.threads = def.numerics.threads > 0 ? def.numerics.threads : 1;  // auto: the caller's choice
  w.density = rho_area;

  std::vector<dem::ParticleDef> particles;
  particles.reserve(sample.disks.size());
  solid_area_ = 0;
  for (const SampleDisk& d : sample.disks) {
    dem::ParticleDef p;
    p.position = {d.x, d.y};
    p.radius = d.radius;
    p.velocity = {d.vx, d.vy};
    p.angular_velocity = d.omega;
    particles.push_back(p);
    solid_area_ += M_PI * d.radius * d.radius;
  }
  std::vector<dem::WallDef> walls = dem::BoxWalls(0.0, sample.width, 0.0, sample.height);
  // Right (1) and top (3) walls are stress-controlled: M_w s'' = F_target - F_grains - c_w s'.
  // Wall 1 (right) spans the height, wall 3 (top) the width: M_w = mass m_mean L / (2 r_mean).
  for (int k : {1, 3}) {
    const double length = k == 1 ? sample.height : sample.width;
    const double wall_mass = def.walls.mass * mean_mass_ * length / (2.0 * mean_r);
    walls[static_cast<std::size_t>(k)].motion = dem::WallMotion::kMobile;
    walls[static_cast<std::size_t>(k)].mass = wall_mass;
    walls[static_cast<std::size_t>(k)].damping = wall_mass / (def.walls.damping_time * t_s_);
  }
  world_ = std::make_unique<dem::World>(w, particles, walls);
  initial_lx_ = l0x_ = sample.width;
  initial_ly_ = l0y_ = sample.height;
}

BiaxialTest::~BiaxialTest() = default;

double BiaxialTest::time() const { return world_->time() / t_s_; }

// Box walls in BoxWalls order (left, right, bottom, top); s = x.n with n the inward normal.
double BiaxialTest::Lx() const { return -world_->WallPosition(1) - world_->WallPosition(0); }
double BiaxialTest::Ly() const { return -world_->WallPosition(3) - world_->WallPosition(2); }

bool BiaxialTest::done() const { return stage_ >= static_cast<int>(def_.stages.size()); }

std::int64_t BiaxialTest::steps_remaining() const {
  std::int64_t n = 0;
  for (int k = stage_; k < static_cast<int>(def_.stages.size()); ++k) {
    const StageDef& s = def_.stages[static_cast<std::size_t>(k)];
    std::int64_t total = 0;
    const double dt = def_.StageDt(static_cast<std::size_t>(k));
    if (s.kind == StageKind::kCyclic) total = Steps(s.period, dt) * s.cycles;
    if (s.kind == StageKind::kHold) total = Steps(s.duration, dt);
    if (s.kind == StageKind::kMonotonic) total = StepsOf(s, dt).total;
    if (s.kind == StageKind::kProtocol) total = ProtocolTotalSteps(s.protocol, dt);
    n += k == stage_ ? std::max<std::int64_t>(0, total - stage_step_) : total;
  }
  return n;
}

void BiaxialTest::ApplyTargets(double sigma1, double sigma2) {
  // F_applied = sigma_target * current wall length (walls.h: positive pushes inwards).
  world_->SetAppliedForce(1, sigma1 * p0_ * Ly());
  world_->SetAppliedForce(3, sigma2 * p0_ * Lx());
}

SampleRow BiaxialTest::Measure() const {
  SampleRow r;
  const double lx = Lx(), ly = Ly();
  r.t = time();
  r.stage = stage_;
  r.sigma1 = 0.5 * (world_->WallForce(0) + world_->WallForce(1)) / (ly * p0_);
  r.sigma2 = 0.5 * (world_->WallForce(2) + world_->WallForce(3)) / (lx * p0_);
  r.eps1 = (l0x_ - lx) / l0x_;
  r.eps2 = (l0y_ - ly) / l0y_;
  r.gamma = r.eps2 - r.eps1;
  std::size_t pairs = 0, sliding = 0;
  world_->ForEachContact([&](const dem::ContactInfo& c) {
    if (c.with_wall) return;
    ++pairs;
    if (c.sliding) ++sliding;
  });
  r.sliding_fraction = pairs ? static_cast<double>(sliding) / static_cast<double>(pairs) : 0.0;
  r.coordination = 2.0 * static_cast<double>(pairs) / static_cast<double>(world_->num_particles());
  r.solid_fraction = solid_area_ / (lx * ly);
  r.kinetic_energy = world_->Stored().Kinetic();
  if (!done() && def_.stages[static_cast<std::size_t>(stage_)].kind == StageKind::kMonotonic &&
      mono_h0_ > 0) {
    // monotonic_analysis.h: strains from the stage start, 2D q and p, phi, I.
    const StageDef& s = def_.stages[static_cast<std::size_t>(stage_)];
    r.monotonic = true;
    r.eps_a = (mono_h0_ - ly) / mono_h0_;
    r.eps_v = r.eps_a + (mono_w0_ - lx) / mono_w0_;
    r.q = r.sigma2 - r.sigma1;
    r.p = 0.5 * (r.sigma1 + r.sigma2);
    r.friction_angle = r.p > 0 ? std::asin(r.q / (2.0 * r.p)) * 180.0 / M_PI : kNaN;
    r.inertial_number = InertialNumber(s.strain_rate, r.p * def_.p0_over_kn);
  }
  return r;
}

void BiaxialTest::CheckHealth() const {
  const double lx = Lx(), ly = Ly();
  std::ostringstream why;
  if (!std::isfinite(lx) || !std::isfinite(ly)) {
    why << "wall position is not finite at t = " << time() << " t_s (step "
        << world_->step_count() << ")";
  } else if (lx < kRunawayShrink * initial_lx_ || ly < kRunawayShrink * initial_ly_ ||
             lx > kRunawayGrow * initial_lx_ || ly > kRunawayGrow * initial_ly_) {
    why << "runaway wall at t = " << time() << " t_s (step " << world_->step_count()
        << "): box " << lx << " x " << ly << " m, initially " << initial_lx_ << " x "
        << initial_ly_ << " m";
  } else if (const dem::HealthReport h = world_->CheckHealth(kMaxOverlapFraction); !h.ok) {
    why << h.message << " (t = " << time() << " t_s)";
    if (h.max_overlap_ratio > kMaxOverlapFraction) {
      // Name the contact: the contact law is far outside its range there (dt too large, or a
      // stiffness far too low for the pressure).
      const auto& p = world_->particles();
      world_->ForEachContact([&](const dem::ContactInfo& c) {
        const double r = c.with_wall ? p.radius[c.i] : std::min(p.radius[c.i], p.radius[c.j]);
        if (c.overlap == h.max_overlap_ratio * r || c.overlap / r == h.max_overlap_ratio) {
          why << ": between particle " << c.id_i << " and " << (c.with_wall ? "wall " : "particle ")
              << c.id_j;
        }
      });
    }
  }
  if (!why.str().empty()) throw RunError(why.str());
}

void BiaxialTest::CheckKineticGrowth() {
  const StageKind kind = def_.stages[static_cast<std::size_t>(stage_)].kind;
  if (kind == StageKind::kCyclic || kind == StageKind::kProtocol) {  // the load changes
    ke_ref_valid_ = false;
    return;
  }
  const dem::StoredEnergy e = world_->Stored();
  const dem::EnergyLedger& l = world_->ledger();
  const double work = l.boundary_work + l.external_work;
  const double kinetic = e.Kinetic();
  const double elastic =
      e.normal_elastic + e.tangential_elastic + e.wall_elastic + e.rolling_elastic;
  if (ke_ref_valid_) {
    const double supplied = std::max(0.0, work - ke_ref_work_);
    const double bound = ke_ref_kinetic_ + ke_ref_elastic_ + supplied;
    if (!std::isfinite(kinetic) || kinetic > kKineticGrowthFactor * bound) {
      // Name the particle that carries the most kinetic energy.
      const auto& p = world_->particles();
      std::size_t worst = 0;
      double worst_e = -1;
      for (std::size_t k = 0; k < p.size(); ++k) {
        const double ek = 0.5 * p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]);
        if (ek > worst_e) {
          worst_e = ek;
          worst = k;
        }
      }
      std::ostringstream why;
      why << "kinetic energy grew without a load increase at t = " << time() << " t_s (step "
          << world_->step_count() << "): E_kin = " << kinetic << " J/m, more than "
          << kKineticGrowthFactor << " x the " << bound
          << " J/m the state at the last check (t = " << ke_ref_t_ << " t_s: E_kin "
          << ke_ref_kinetic_ << ", E_elastic " << ke_ref_elastic_
          << ") and the load's work since (" << supplied << ") can supply; fastest particle index "
          << worst << " (E_kin " << worst_e << " J/m); dt too large for the stiffest contact?";
      throw RunError(why.str());
    }
  }
  ke_ref_valid_ = true;
  ke_ref_kinetic_ = kinetic;
  ke_ref_elastic_ = elastic;
  ke_ref_work_ = work;
  ke_ref_t_ = time();
}

void BiaxialTest::TakeSample(BiaxialObserver* obs) {
  CheckHealth();
  CheckKineticGrowth();
  const StageKind kind = def_.stages[static_cast<std::size_t>(stage_)].kind;
  if (!obs && kind != StageKind::kMonotonic) return;
  SampleRow r = Measure();
  if (r.monotonic) {
    monotonic_.push_back({stage_, r.eps_a, r.eps_v, r.sigma1, r.q, r.p, r.friction_angle,
                          r.inertial_number});
  }
  if (!obs) return;
  const StageDef& s = def_.stages[static_cast<std::size_t>(stage_)];
  if (s.kind == StageKind::kCyclic && stage_step_ > 0) {
    const std::int64_t spc = Steps(s.period, StageDt());
    r.cycle = static_cast<int>((stage_step_ - 1) / spc) + 1;
    acc_->sliding_sum += r.sliding_fraction;
    acc_->sliding_count += 1;
  }
  if (s.kind == StageKind::kProtocol) {
    const ProtocolPosition at =
        ProtocolPositionAt(s.protocol, ProtocolStepsOf(s.protocol, StageDt()), stage_step_);
    r.protocol = true;
    r.sequence = at.sequence;
    r.cycle = at.cycle;
  }
  obs->OnSample(r);
}

bool BiaxialTest::Equilibrated(const EquilibriumDef& u, std::string* status) const {
  const dem::StoredEnergy e = world_->Stored();
  const double elastic =
      e.normal_elastic + e.tangential_elastic + e.wall_elastic + e.rolling_elastic;
  const double ke_ratio = elastic > 0 ? e.Kinetic() / elastic : INFINITY;
  const double err1 = std::fabs(world_->WallForce(1) / (Ly() * p0_) - 1.0);
  const double err2 = std::fabs(world_->WallForce(3) / (Lx() * p0_) - 1.0);
  // Unbalanced force: mean net force on a grain over the mean contact force.
  const auto& p = world_->particles();
  double net = 0;
  for (std::size_t k = 0; k < p.size(); ++k) net += std::hypot(p.fx[k], p.fy[k]);
  net /= static_cast<double>(p.size());
  double contact = 0;
  std::size_t n = 0;
  world_->ForEachContact([&](const dem::ContactInfo& c) {
    contact += std::hypot(c.normal_force, c.tangential_force);
    ++n;
  });
  const double unbalanced = n ? net / (contact / static_cast<double>(n)) : INFINITY;
  std::ostringstream s;
  s << "E_kin/E_el = " << ke_ratio << ", wall stress errors " << err1 << ", " << err2
    << ", unbalanced force " << unbalanced;
  *status = s.str();
  return ke_ratio < u.kinetic_energy_ratio && err1 < u.wall_stress_error &&
         err2 < u.wall_stress_error && unbalanced < u.unbalanced_force;
}

void BiaxialTest::EndStage(const std::string& how, BiaxialObserver* obs, const StageEnd* prep) {
  StageEnd e;
  if (prep) e = *prep;
  e.stage = stage_;
  e.solid_fraction = SolidFraction();
  // The stage began where the previous one ended (times are world times: stages may have
  // different time steps).
  e.t_start = stage_ends_.empty() ? 0.0 : stage_ends_.back().t_end;
  e.t_end = time();
  e.ended = how;
  stage_ends_.push_back(e);
  ++stage_;
  stage_step_ = 0;
  stage_start_step_ = world_->step_count();
  if (!done()) UseStageNumerics();  // before the checkpoint below: it records the next stage's dt
  UseStageWalls();
  if (obs) {
    obs->OnStageEnd(*this, e);
    obs->OnCheckpoint(*this);
  }
}

double BiaxialTest::SolidFraction() const { return solid_area_ / (Lx() * Ly()); }

double BiaxialTest::CyclingStartSolidFraction() const {
  return cyclic_started_ ? solid_area_ / (l0x_ * l0y_) : kNaN;
}

bool BiaxialTest::Compress(const EquilibriumDef& until,
                           BiaxialObserver* obs,
                           bool trial,
                           std::int64_t phase_start,
                           double ramp_time,
                           std::string* how) {
  const std::int64_t check = Steps(until.check_every, StageDt());
  const std::int64_t sample = Steps(def_.output.sample_interval, StageDt());
  const std::int64_t max_steps = Steps(until.max_time, StageDt());
  const std::int64_t ramp = ramp_time > 0 ? Steps(ramp_time, StageDt()) : 0;
  for (;;) {
    // The target at the end of the step: P0 (k + 1) / ramp during the ramp, then P0.
    const std::int64_t done = stage_step_ - phase_start;
    const double f =
        done < ramp ? static_cast<double>(done + 1) / static_cast<double>(ramp) : 1.0;
    ApplyTargets(f, f);
    world_->Step();
    ++stage_step_;
    const std::int64_t k = stage_step_ - phase_start;  // steps of this phase
    if (k % sample == 0) {
      TakeSample(trial ? nullptr : obs);
      if (obs && !obs->KeepGoing()) return false;
    }
    if (k % check == 0 && k >= ramp) {
      std::string status;
      if (Equilibrated(until, &status)) {
        *how = "equilibrium: " + status;
        return true;
      }
      if (k >= max_steps) {
        *how = "max_time reached before equilibrium (warning): " + status;
        return true;
      }
    }
  }
}

bool BiaxialTest::CheckpointAllowed() const {
  if (done()) return true;
  const StageDef& s = def_.stages[static_cast<std::size_t>(stage_)];
  return !(s.kind == StageKind::kCompression && s.preparation.active());
}

bool BiaxialTest::CompressPrepared(const StageDef& s,
                                   double mu_p,
                                   BiaxialObserver* obs,
                                   bool trial,
                                   std::string* how) {
  std::string first, second;
  world_->SetFrictionCoefficient(mu_p);
  const bool ok = Compress(s.until, obs, trial, stage_step_, s.ramp_time, &first);
  world_->SetFrictionCoefficient(def_.material.friction);
  if (!ok || !Compress(s.until, obs, trial, stage_step_, 0.0, &second)) return false;
  std::ostringstream o;
  o << "prepared at friction " << mu_p << " (" << first << "), then at friction "
    << def_.material.friction << ": " << second;
  *how = o.str();
  return true;
}

double BiaxialTest::SearchPreparationFriction(const StageDef& s,
                                              BiaxialObserver* obs,
                                              int* trials,
                                              std::string* note) {
  const PreparationDef& pr = s.preparation;
  std::stringstream start;
  Save(start);
  const std::string start_state = start.str();
  struct Trial {
    double mu, phi;
  };
  std::vector<Trial> done;
  std::vector<std::string> broke;  // trials that broke down (RunError), as "mu_p: why"
  auto restore = [&] {
    std::istringstream back(start_state);
    Restore(back);
    world_->SetFrictionCoefficient(def_.material.friction);
  };
  // One trial compression from the start state, which is put back afterwards; false if the
  // observer stopped (the test is then mid-trial: only a restore from a checkpoint continues
  // it). A trial that breaks down (a violent compression
  // at a high mu_p: the overlap guard) is recorded in `broke` and leaves no entry in `done`.
  auto run = [&](double mu) {
    std::string how;
    try {
      if (!CompressPrepared(s, mu, obs, true, &how)) return false;
    } catch (const RunError& e) {
      std::ostringstream b;
      b << mu << ": " << e.what();
      broke.push_back(b.str());
      restore();
      return true;
    }
    done.push_back({mu, SolidFraction()});
    restore();
    return true;
  };
  auto trials_used = [&] { return static_cast<int>(done.size() + broke.size()); };
  const double target = pr.solid_fraction, tol = pr.tolerance;
  auto within = [&] { return std::fabs(done.back().phi - target) <= tol; };
  double lo = pr.friction_min, hi = pr.friction_max;
  if (!run(lo)) return 0;
  if (done.empty()) {
    throw RunError("preparation: the compression at the lowest preparation friction broke down (" +
                   broke.front() + ")");
  }
  // The two ends of the range first (a trial at hi that breaks down lowers hi to the geometric
  // mean with lo and counts as a trial). Phi usually falls as mu_p grows, but the compression
  // at the test friction that follows can reverse that (a loose packing collapsing past a dense
  // one), so the bracket's orientation is taken from the ends. A target outside
  // [min, max] of the ends cannot be met; inside, bisect in ln mu_p.
  if (!within()) {
    const double phi_lo = done.back().phi;
    bool hi_ok = false;
    while (!hi_ok && trials_used() < pr.max_trials) {
      const std::size_t before = done.size();
      if (!run(hi)) return 0;
      hi_ok = done.size() > before;
      if (!hi_ok) hi = std::sqrt(lo * hi);
    }
    const double phi_hi = hi_ok ? done.back().phi : phi_lo;
    const bool dense_at_lo = phi_lo > phi_hi;
    const bool bracketed = hi_ok && !within() && (target - phi_lo) * (target - phi_hi) < 0.0;
    while (bracketed && trials_used() < pr.max_trials) {
      const double mid = std::sqrt(lo * hi);
      const std::size_t before = done.size();
      if (!run(mid)) return 0;
      if (done.size() == before) {  // broke down: stay below it
        hi = mid;
        continue;
      }
      if (within()) break;
      ((done.back().phi > target) == dense_at_lo ? lo : hi) = mid;
    }
  }
  const Trial* best = &done.front();
  for (const Trial& t : done) {
    if (std::fabs(t.phi - target) < std::fabs(best->phi - target)) best = &t;
  }
  *trials = trials_used();
  std::ostringstream o;
  o << "target solid fraction " << target << " +- " << tol << ": " << best->phi
    << " at preparation friction " << best->mu << " after " << trials_used() << " trial"
    << (trials_used() == 1 ? "" : "s");
  for (const std::string& b : broke) o << " (trial at preparation friction " << b << ")";
  if (std::fabs(best->phi - target) > tol) {
    o << " (warning: not within tolerance; the trials reached solid fractions from "
      << std::min_element(done.begin(), done.end(),
                          [](const Trial& a, const Trial& b) { return a.phi < b.phi; })->phi
      << " to "
      << std::max_element(done.begin(), done.end(),
                          [](const Trial& a, const Trial& b) { return a.phi < b.phi; })->phi
      << " with preparation friction in [" << pr.friction_min << ", " << pr.friction_max << "])";
  }
  *note = o.str();
  return best->mu;
}

bool BiaxialTest::RunCompression(const StageDef& s, BiaxialObserver* obs) {
  if (stage_step_ == 0) TakeSample(obs);
  const PreparationDef& pr = s.preparation;
  std::string how, search;
  double mu_p = pr.friction;
  int trials = 0;
  if (pr.solid_fraction > 0) {
    mu_p = SearchPreparationFriction(s, obs, &trials, &search);
    if (mu_p <= 0) return false;
  }
  // A plain compression counts its steps from the stage start, so that a checkpoint taken in
  // it (a signal) resumes on the same sample and check steps; a prepared one takes none.
  const bool ok = mu_p > 0 ? CompressPrepared(s, mu_p, obs, false, &how)
                           : Compress(s.until, obs, false, 0, s.ramp_time, &how);
  if (!ok) return false;
  if (!search.empty()) how = search + "; " + how;
  StageEnd prep;
  prep.preparation_friction = mu_p > 0 ? mu_p : 0.0;
  prep.preparation_trials = trials;
  EndStage(how, obs, &prep);
  return true;
}

bool BiaxialTest::RunHold(const StageDef& s, BiaxialObserver* obs) {
  const std::int64_t total = Steps(s.duration, StageDt());
  const std::int64_t sample = Steps(def_.output.sample_interval, StageDt());
  while (stage_step_ < total) {
    ApplyTargets(1.0, 1.0);
    world_->Step();
    ++stage_step_;
    if (stage_step_ % sample == 0 || stage_step_ == total) {
      TakeSample(obs);
      if (obs && !obs->KeepGoing()) return false;
    }
  }
  EndStage("duration", obs);
  return true;
}

bool BiaxialTest::RunMonotonic(const StageDef& s, BiaxialObserver* obs) {
  const MonotonicSteps steps = StepsOf(s, StageDt());
  const std::int64_t total = steps.total;
  const std::int64_t stride = std::max<std::int64_t>(1, total / s.samples);
  // Ten times denser over the first hundredth of the stage: the initial tangent modulus is read
  // where q has risen by 20 % of its largest value, often within a few evenly spaced samples.
  const std::int64_t fine = std::max<std::int64_t>(1, stride / 10), fine_end = total / 100;
  const std::int64_t every =
      def_.output.checkpoint_every_cycles > 0  // a whole number of strides (samples)
          ? stride * std::max<std::int64_t>(1, total / 10 / stride)
          : 0;
  if (stage_step_ == 0) {
    mono_h0_ = Ly();
    mono_w0_ = Lx();
    TakeSample(obs);
  }
  // The top wall (s = -y_top, walls.h) moves inwards at eps_a' H0 (s' > 0 compresses), reached
  // linearly over the ramp: a velocity step would hit the packing (a stress wave of ~0.2 P0 at
  // I = 1e-3 on 64 disks) and spoil the initial modulus.
  const double velocity = s.strain_rate / t_s_ * mono_h0_;
  while (stage_step_ < total) {
    const double f = stage_step_ < steps.ramp
                         ? (static_cast<double>(stage_step_) + 0.5) / static_cast<double>(steps.ramp)
                         : 1.0;
    world_->SetWallVelocity(3, f * velocity);
    ApplyTargets(1.0, 1.0);  // sigma_1 = P0; the top wall's applied force is not used
    world_->Step();
    ++stage_step_;
    if (stage_step_ % stride == 0 || stage_step_ == total ||
        (stage_step_ <= fine_end && stage_step_ % fine == 0)) {
      TakeSample(obs);
      if (obs && !obs->KeepGoing()) return false;
      if (obs && every > 0 && stage_step_ % every == 0 && stage_step_ < total) {
        obs->OnCheckpoint(*this);
      }
    }
  }
  std::ostringstream how;
  how << "axial strain " << (mono_h0_ - Ly()) / mono_h0_ << " reached";
  EndStage(how.str(), obs);
  return true;
}

bool BiaxialTest::RunProtocol(const StageDef& s, BiaxialObserver* obs) {
  const ProtocolStageDef& pr = s.protocol;
  const ProtocolSteps st = ProtocolStepsOf(pr, StageDt());
  const std::int64_t stride =
      std::max<std::int64_t>(1, st.Cycle() / def_.output.samples_per_cycle);
  if (stage_step_ == 0) {
    proto_h0_ = Ly();  // the specimen height of T 307's strains
    *proto_acc_ = ProtocolAccumulator{};
    TakeSample(obs);
  }
  const int every = def_.output.checkpoint_every_cycles;
  std::int64_t offset = 0;  // the stage step at which row r starts
  for (std::size_t r = 0; r < pr.rows.size(); ++r) {
    const ProtocolRowDef& row = pr.rows[r];
    const std::int64_t n_cycles = pr.CyclesRun(row);
    const std::int64_t length = st.Ramp() + n_cycles * st.Cycle();
    const ProtocolTargets from = RestTargets(pr, r > 0 ? &pr.rows[r - 1] : nullptr);
    const ProtocolTargets to = RestTargets(pr, &row);
    const double sigma3 = to.sigma1;
    while (stage_step_ < offset + length) {
      const std::int64_t k = stage_step_ - offset;
      const bool ramp = k < st.Ramp();
      const std::int64_t j = ramp ? k : (k - st.Ramp()) % st.Cycle();  // step in ramp or cycle
      ProtocolTargets t;
      if (ramp) {  // linearly from the previous rest state to this row's
        const double f = static_cast<double>(k + 1) / static_cast<double>(st.Ramp());
        t = {from.sigma1 + f * (to.sigma1 - from.sigma1), from.sigma2 + f * (to.sigma2 - from.sigma2)};
      } else {
        t = CycleTargets(pr, row, st, j);
      }
      ProtocolAccumulator& a = *proto_acc_;
      if (!ramp && j == 0) a = ProtocolAccumulator{};
      ApplyTargets(t.sigma1, t.sigma2);
      world_->Step();
      ++stage_step_;
      if (!ramp) {
        const double lx = Lx(), ly = Ly();
        const double s1 = 0.5 * (world_->WallForce(0) + world_->WallForce(1)) / (ly * p0_);
        const double s2 = 0.5 * (world_->WallForce(2) + world_->WallForce(3)) / (lx * p0_);
        const double eps_a = (proto_h0_ - ly) / proto_h0_;
        a.sigma1_sum += s1;
        a.sigma1_error = std::max(a.sigma1_error, std::fabs(s1 - sigma3) / sigma3);
        // The recoverable strain is read from where the measured sigma_2 peaks (the end of
        // loading), as in a cyclic stage (docs/design.md §3).
        if (s2 > a.sigma2_peak) {
          a.sigma2_peak = s2;
          a.eps_peak = eps_a;
        }
        if (j < st.pulse) {
          const double x = std::sin(M_PI * static_cast<double>(j + 1) / static_cast<double>(st.pulse));
          a.sx += x * x;
          a.sxx += x * x * x * x;
          a.sy += s2;
          a.sxy += x * x * s2;
          ++a.pulse_steps;
        }
      }
      // A sample that flows under the load is stopped at once: an axial strain of twice the
      // limit cannot be mostly recoverable, so the permanent strain is beyond the limit too.
      if (const double eps_now = (proto_h0_ - Ly()) / proto_h0_;
          eps_now > 2.0 * pr.max_permanent_strain) {
        TakeSample(obs);
        std::ostringstream how;
        how << "terminated: axial strain " << eps_now << " above twice max_permanent_strain "
            << pr.max_permanent_strain << " within sequence " << row.sequence
            << (ramp ? ", in the ramp to it" : ", cycle " + std::to_string(
                                                   (k - st.Ramp()) / st.Cycle() + 1))
            << " (the sample failed under the load)";
        EndStage(how.str(), obs);
        return true;
      }
      const bool cycle_end = !ramp && j + 1 == st.Cycle();
      if (stage_step_ % stride == 0 || cycle_end) {
        TakeSample(obs);
        if (obs && !obs->KeepGoing()) return false;
      }
      if (!cycle_end) continue;
      ProtocolCycle c;
      c.stage = stage_;
      c.sequence = row.sequence;
      c.cycle = static_cast<int>((k - st.Ramp()) / st.Cycle()) + 1;
      c.t_end = static_cast<double>(stage_step_) * StageDt();
      c.sigma3 = a.sigma1_sum / static_cast<double>(st.Cycle());
      const double np = static_cast<double>(a.pulse_steps);
      c.sigma_d = (np * a.sxy - a.sx * a.sy) / (np * a.sxx - a.sx * a.sx);
      c.sigma3_target = sigma3;
      c.sigma_d_target = row.sigma_cyclic / pr.stress_scale;
      c.sigma_contact_target = row.sigma_contact / pr.stress_scale;
      const double eps_end = (proto_h0_ - Ly()) / proto_h0_;
      c.eps_r = a.eps_peak - eps_end;
      c.eps_p = eps_end;
      c.sigma1_error = a.sigma1_error;
      protocol_.push_back(c);
      if (c.eps_p > pr.max_permanent_strain) {
        // AASHTO T 307: the test stops when the permanent axial strain exceeds 5 %.
        std::ostringstream how;
        how << "terminated: permanent axial strain " << c.eps_p << " above "
            << pr.max_permanent_strain << " at sequence " << row.sequence << ", cycle " << c.cycle;
        EndStage(how.str(), obs);
        return true;
      }
      const bool stage_end = stage_step_ == ProtocolTotalSteps(pr, StageDt());
      std::int64_t done_in_stage = 0;
      for (const ProtocolCycle& q : protocol_) done_in_stage += q.stage == stage_ ? 1 : 0;
      if (obs && every > 0 && !stage_end && done_in_stage % every == 0) obs->OnCheckpoint(*this);
    }
    offset += length;
  }
  EndStage("protocol done", obs);
  return true;
}

void BiaxialTest::UseStageWalls() {
  const bool strain_controlled =
      !done() && def_.stages[static_cast<std::size_t>(stage_)].kind == StageKind::kMonotonic;
  world_->SetWallMotion(3, strain_controlled ? dem::WallMotion::kPrescribed
                                             : dem::WallMotion::kMobile);
}

bool BiaxialTest::RunCyclic(const StageDef& s, BiaxialObserver* obs) {
  const std::int64_t spc = Steps(s.period, StageDt());  // steps per cycle (t0)
  const std::int64_t total = spc * s.cycles;
  const std::int64_t stride = std::max<std::int64_t>(1, spc / def_.output.samples_per_cycle);
  if (!cyclic_started_) {
    // L0: the box at the start of cyclic loading (docs/design.md §2).
    l0x_ = Lx();
    l0y_ = Ly();
    cyclic_started_ = true;
  }
  if (stage_step_ == 0) TakeSample(obs);
  while (stage_step_ < total) {
    const std::int64_t j = stage_step_ % spc;  // steps done in the current cycle
    CycleAccumulator& a = *acc_;
    if (j == 0) {
      a = CycleAccumulator{};
      a.ledger_start = world_->ledger();
      a.stored_start = world_->Stored().Total();
      a.area_start = Lx() * Ly();
      const SampleRow m = Measure();
      a.q_prev = m.sigma2 - m.sigma1;
      a.gamma_prev = m.gamma;
    }
    // Eq. 11 at the end of the step: sigma_2 = P0 {1 + (dsigma/2) [1 - cos(2 pi t / t0)]}.
    const double phase = static_cast<double>(j + 1) / static_cast<double>(spc);
    ApplyTargets(1.0, 1.0 + 0.5 * s.dsigma * (1.0 - std::cos(2.0 * M_PI * phase)));
    world_->Step();
    ++stage_step_;
    // Cheap per-step measures: the loop area by the trapezoidal rule and the sigma_1 error.
    const double lx = Lx(), ly = Ly();
    const double s1 = 0.5 * (world_->WallForce(0) + world_->WallForce(1)) / (ly * p0_);
    const double s2 = 0.5 * (world_->WallForce(2) + world_->WallForce(3)) / (lx * p0_);
    const double eps1 = (l0x_ - lx) / l0x_, eps2 = (l0y_ - ly) / l0y_;
    const double q = s2 - s1, gamma = eps2 - eps1;
    a.a_h += 0.5 * (q + a.q_prev) * (gamma - a.gamma_prev);
    a.q_prev = q;
    a.gamma_prev = gamma;
    a.sigma1_error = std::max(a.sigma1_error, std::fabs(s1 - 1.0));
    a.sigma1_sq += (s1 - 1.0) * (s1 - 1.0);
    // The resilient strains are measured from the end of loading, "just before unloading
    // starts" (paper Sec. IV): the step where the measured sigma_2 peaks, which lags the
    // commanded peak at t0/2 by the servo's response.
    if (s2 > a.sigma2_peak) {
      a.sigma2_peak = s2;
      a.eps1_peak = eps1;
      a.eps2_peak = eps2;
    }
    if ((j + 1) % stride == 0 || j + 1 == spc) {
      TakeSample(obs);
      if (obs && !obs->KeepGoing()) return false;
    }
    if (j + 1 == spc) {
      CycleRecord c;
      c.stage = stage_;
      c.cycle = static_cast<int>(stage_step_ / spc);
      c.t_end = static_cast<double>(stage_step_) * StageDt();
      c.gamma_p = gamma;
      FillResilient(a.eps1_peak, a.eps2_peak, eps1, eps2, s.dsigma, &c);
      c.A_H_loop = a.a_h;
      const dem::EnergyLedger& l = world_->ledger();
      const dem::EnergyLedger& l0 = a.ledger_start;
      c.dissipated_friction = l.friction - l0.friction;
      c.dissipated_viscous = (l.Dissipated() - l.friction) - (l0.Dissipated() - l0.friction);
      c.boundary_work =
          (l.boundary_work + l.external_work) - (l0.boundary_work + l0.external_work);
      c.stored_energy_change = world_->Stored().Total() - a.stored_start;
      const double dissipated = c.dissipated_friction + c.dissipated_viscous;
      c.dissipated_energy = dissipated / (p0_ * a.area_start);
      c.energy_balance_error = (c.boundary_work - c.stored_energy_change - dissipated) /
                               std::max(std::fabs(c.boundary_work), dissipated);
      c.sliding_fraction = a.sliding_count > 0 ? a.sliding_sum / a.sliding_count : 0.0;
      const SampleRow m = Measure();
      c.coordination = m.coordination;
      c.solid_fraction = m.solid_fraction;
      c.sigma1_error = a.sigma1_error;
      c.sigma1_rms_error = std::sqrt(a.sigma1_sq / static_cast<double>(spc));
      cycles_.push_back(c);
      if (obs) obs->OnCycle(*this, c);
      const int every = def_.output.checkpoint_every_cycles;
      if (stage_step_ < total && every > 0 && c.cycle % every == 0 && obs) {
        obs->OnCheckpoint(*this);
      }
    }
  }
  EndStage("cycles done", obs);
  return true;
}

std::size_t BiaxialTest::StageIndex() const {
  const int last = static_cast<int>(def_.stages.size()) - 1;
  return static_cast<std::size_t>(std::min(stage_, last));
}

double BiaxialTest::StageDt() const { return def_.StageDt(StageIndex()); }

void BiaxialTest::UseStageNumerics() {
  world_->SetIntegrator(def_.StageIntegrator(StageIndex()));
  world_->SetTimeStep(StageDt() * t_s_);
}

bool BiaxialTest::Run(BiaxialObserver* obs) {
  while (!done()) {
    const StageDef& s = def_.stages[static_cast<std::size_t>(stage_)];
    UseStageNumerics();
    UseStageWalls();
    bool finished = false;
    switch (s.kind) {
      case StageKind::kCompression: finished = RunCompression(s, obs); break;
      case StageKind::kCyclic: finished = RunCyclic(s, obs); break;
      case StageKind::kHold: finished = RunHold(s, obs); break;
      case StageKind::kMonotonic: finished = RunMonotonic(s, obs); break;
      case StageKind::kProtocol: finished = RunProtocol(s, obs); break;
    }
    if (!finished) return false;
  }
  return true;
}

void BiaxialTest::Save(std::ostream& out) const {
  out.write(kCheckpointMagic, sizeof(kCheckpointMagic));
  Put(out, stage_);
  Put(out, stage_step_);
  Put(out, stage_start_step_);
  Put(out, cyclic_started_);
  Put(out, l0x_);
  Put(out, l0y_);
  Put(out, static_cast<std::uint64_t>(cycles_.size()));
  for (const CycleRecord& c : cycles_) Put(out, c);
  Put(out, static_cast<std::uint64_t>(stage_ends_.size()));
  for (const StageEnd& e : stage_ends_) {
    Put(out, e.stage);
    Put(out, e.t_start);
    Put(out, e.t_end);
    PutString(out, e.ended);
    Put(out, e.preparation_friction);
    Put(out, e.solid_fraction);
    Put(out, e.preparation_trials);
  }
  Put(out, *acc_);
  world_->Save(out);
  Put(out, kMonotonicTag);
  Put(out, mono_h0_);
  Put(out, mono_w0_);
  Put(out, static_cast<std::uint64_t>(monotonic_.size()));
  for (const MonotonicPoint& m : monotonic_) Put(out, m);
  Put(out, kProtocolTag);
  Put(out, proto_h0_);
  Put(out, *proto_acc_);
  Put(out, static_cast<std::uint64_t>(protocol_.size()));
  for (const ProtocolCycle& c : protocol_) Put(out, c);
}

void BiaxialTest::Restore(std::istream& in) { RestoreImpl(in, 0.0); }

void BiaxialTest::RestoreSavedAt(std::istream& in, double saved_dt) {
  RestoreImpl(in, saved_dt);
}

void BiaxialTest::RestoreImpl(std::istream& in, double saved_dt) {
  char magic[sizeof(kCheckpointMagic)];
  in.read(magic, sizeof(magic));
  if (!in || !std::equal(magic, magic + sizeof(magic), kCheckpointMagic)) {
    throw std::runtime_error("checkpoint: not a ratchet biaxial-test checkpoint");
  }
  Get(in, &stage_);
  Get(in, &stage_step_);
  Get(in, &stage_start_step_);
  Get(in, &cyclic_started_);
  Get(in, &l0x_);
  Get(in, &l0y_);
  std::uint64_t n = 0;
  Get(in, &n);
  cycles_.resize(n);
  for (CycleRecord& c : cycles_) Get(in, &c);
  Get(in, &n);
  stage_ends_.resize(n);
  for (StageEnd& e : stage_ends_) {
    Get(in, &e.stage);
    Get(in, &e.t_start);
    Get(in, &e.t_end);
    e.ended = GetString(in);
    Get(in, &e.preparation_friction);
    Get(in, &e.solid_fraction);
    Get(in, &e.preparation_trials);
  }
  Get(in, acc_.get());
  // The world was saved running the stage under way, with its integrator, at its dt (or at
  // the writer's saved_dt), and with its wall motion.
  UseStageNumerics();
  if (saved_dt > 0) world_->SetTimeStep(saved_dt * t_s_);
  UseStageWalls();
  world_->Restore(in);
  UseStageNumerics();
  mono_h0_ = mono_w0_ = 0;
  monotonic_.clear();
  if (in.peek() != std::char_traits<char>::eof()) {  // (none in an older checkpoint)
    std::uint32_t tag = 0;
    Get(in, &tag);
    if (tag != kMonotonicTag) throw std::runtime_error("checkpoint: corrupt monotonic block");
    Get(in, &mono_h0_);
    Get(in, &mono_w0_);
    Get(in, &n);
    if (n > (std::uint64_t{1} << 32)) throw std::runtime_error("checkpoint: corrupt monotonic block");
    monotonic_.resize(n);
    for (MonotonicPoint& m : monotonic_) Get(in, &m);
  }
  proto_h0_ = 0;
  *proto_acc_ = ProtocolAccumulator{};
  protocol_.clear();
  if (in.peek() != std::char_traits<char>::eof()) {  // (none in an older checkpoint)
    std::uint32_t tag = 0;
    Get(in, &tag);
    if (tag != kProtocolTag) throw std::runtime_error("checkpoint: corrupt protocol block");
    Get(in, &proto_h0_);
    Get(in, proto_acc_.get());
    Get(in, &n);
    if (n > (std::uint64_t{1} << 32)) throw std::runtime_error("checkpoint: corrupt protocol block");
    protocol_.resize(n);
    for (ProtocolCycle& c : protocol_) Get(in, &c);
  }
  ke_ref_valid_ = false;
}

std::uint64_t BiaxialTest::StateHash() const {
  // The world's hash and the test's own counters. Compared only within a process (tests of
  // resume and determinism), never stored: a checkpoint holds the state itself.
  dem::Fnv1a64 h;
  h.Value(world_->StateHash());
  h.Value(static_cast<std::uint64_t>(stage_));
  h.Value(static_cast<std::uint64_t>(stage_step_));
  h.Value(static_cast<std::uint64_t>(cycles_.size()));
  h.Value(static_cast<std::uint64_t>(monotonic_.size()));
  h.Value(static_cast<std::uint64_t>(protocol_.size()));
  return h.digest();
}

}  // namespace biaxial
