// The virtual biaxial test (paper Secs. III-IV; docs/design.md §§2-3): a sample of disks between four
// walls, the right (sigma_1) and top (sigma_2) walls stress-controlled, run through an ordered
// list of stages (isotropic compression to equilibrium, cyclic loading by Eq. 11, holds,
// strain-controlled monotonic loading), with the per-cycle measurements of docs/design.md §3.
//
// All times count in whole steps, so that stage ends, samples, the peak of sigma_2 and cycle
// ends fall on the same steps in an interrupted-and-resumed run as in a straight one: the
// loading period is t0 = round(period / dt) steps, and sigma_2's commanded peak is at t0 / 2. The
// resilient strains of a cycle are taken from the step where the measured sigma_2 peaks (the end
// of loading) to the end of the cycle.
//
// Stress control: before every step the mobile walls get F_applied = sigma_target * L, L the
// current length of the wall (walls.h). The measured wall stresses are the grains' forces on the
// two opposite walls averaged, divided by the wall length: sigma_1 = (F_left + F_right) / (2 L_y).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "dem/biaxial/definition.h"
#include "dem/biaxial/cycle_analysis.h"
#include "dem/biaxial/monotonic_analysis.h"
#include "dem/biaxial/protocol_stage.h"
#include "dem/biaxial/timeseries.h"
#include "dem/world.h"

namespace biaxial {

class BiaxialTest;

struct StageEnd {
  int stage = 0;
  double t_start = 0;  // [t_s] since the start of the run
  double t_end = 0;    // [t_s]
  std::string ended;   // how the stage ended
  // A compression with a preparation (PreparationDef): the preparation friction used, the solid
  // fraction at the end of the stage, and the trial compressions of a target search (0 without).
  double preparation_friction = 0;  // mu_p [-]; 0 = none
  double solid_fraction = 0;        // Phi at the end of the stage [-]
  int preparation_trials = 0;
};

// Receives what the test produces, in order. All callbacks are optional.
class BiaxialObserver {
 public:
  virtual ~BiaxialObserver() = default;
  virtual void OnSample(const SampleRow& /*row*/) {}
  // A cycle has completed (its record is the last of test.cycles()).
  virtual void OnCycle(const BiaxialTest& /*test*/, const CycleRecord& /*record*/) {}
  virtual void OnStageEnd(const BiaxialTest& /*test*/, const StageEnd& /*end*/) {}
  // The test is at a point where a checkpoint may be taken (test.Save() is valid here).
  virtual void OnCheckpoint(const BiaxialTest& /*test*/) {}
  // Called every sample; returning false stops Run() at once (it can be resumed from the last
  // checkpoint, not from here).
  virtual bool KeepGoing() { return true; }
};

// A run that cannot continue: NaN, a runaway wall, ... with what, where and when.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BiaxialTest {
 public:
  // Builds the sample (generated from def.seed or read from def.sample.particle_file) and the
  // engine. Throws std::runtime_error (sample) or dem::InputError (engine definition).
  explicit BiaxialTest(const BiaxialDef& def);
  ~BiaxialTest();

  // Runs the remaining protocol. Returns true when every stage is done, false if the observer
  // stopped it. Throws RunError when the run breaks down.
  bool Run(BiaxialObserver* observer);
  bool done() const;

  const BiaxialDef& def() const { return def_; }
  const dem::World& world() const { return *world_; }
  const std::vector<CycleRecord>& cycles() const { return cycles_; }
  const std::vector<StageEnd>& stage_ends() const { return stage_ends_; }
  // The samples of every monotonic stage so far, in order (monotonic_analysis.h).
  const std::vector<MonotonicPoint>& monotonic_points() const { return monotonic_; }
  // The load cycles of every protocol stage so far, in order (protocol_stage.h).
  const std::vector<ProtocolCycle>& protocol_cycles() const { return protocol_; }
  int current_stage() const { return stage_; }
  double time() const;  // [t_s] since the start of the run
  // Fraction of the protocol's steps done, with compression counted by its elapsed time.
  std::int64_t steps_done() const { return world_->step_count(); }
  // Steps the known part of the protocol still needs (cyclic stages and holds exactly;
  // a compression stage under way counts 0).
  std::int64_t steps_remaining() const;

  // Sample state now (stresses, strains, contact statistics).
  SampleRow Measure() const;
  double t_s() const { return t_s_; }
  double P0() const { return p0_; }  // [N/m]
  // Box lengths now and at the start of cyclic loading (L0; the initial box before) [m].
  double Lx() const;
  double Ly() const;
  double L0x() const { return l0x_; }
  // Solid fraction at the start of cyclic loading (disk area over the box L0x x L0y) [-]; NaN
  // before cycling has started.
  double CyclingStartSolidFraction() const;
  double L0y() const { return l0y_; }

  // Checkpoint: the engine state and the test's own (stage, step counters, cycle accumulators,
  // records). Restore requires a test built from the same definition.
  void Save(std::ostream& out) const;
  void Restore(std::istream& in);
  // Restore() of a checkpoint that a test of another time step for the stage under way wrote
  // (the engine's checkpoint records the time step in force; Restore() expects this test's):
  // `saved_dt` [t_s] is the writer's, and the stage continues at this test's own. Nothing of the
  // state depends on the time step in force (the integrators hold unscaled derivatives), so a
  // packing saved at the start of a stage serves every time step of that stage (shared
  // compressions, app/run/compression_cache.h).
  void RestoreSavedAt(std::istream& in, double saved_dt);
  // Whether Save() here gives a checkpoint a resume can continue from: everywhere but inside a
  // compression with a preparation (its phase, its trial and the friction in force are not in
  // the checkpoint; such a stage restarts from its beginning).
  bool CheckpointAllowed() const;
  std::uint64_t StateHash() const;

 private:
  struct CycleAccumulator;
  struct ProtocolAccumulator;
  void ApplyTargets(double sigma1, double sigma2);
  bool RunCompression(const StageDef& s, BiaxialObserver* obs);
  // Compresses isotropically to `until` at the world's current friction; `how` gets the outcome
  // ("equilibrium: ..." or "max_time reached ... (warning)"). Samples go to `obs` unless it is a
  // trial (the observer is then asked only whether to keep going). False if the observer stopped.
  // `phase_start`: the stage step the phase began at (sample and check steps count from it).
  // `ramp_time` [t_s]: the targets rise linearly from 0 to P0 over this time from the phase
  // start, and equilibrium is checked only after it (StageDef::ramp_time); 0 = no ramp.
  bool Compress(const EquilibriumDef& until, BiaxialObserver* obs, bool trial,
                std::int64_t phase_start, double ramp_time, std::string* how);
  // A compression with a preparation friction mu_p (PreparationDef): at mu_p, then at
  // material.friction. False if the observer stopped.
  bool CompressPrepared(const StageDef& s, double mu_p, BiaxialObserver* obs, bool trial,
                        std::string* how);
  // The preparation friction that brings the solid fraction to the stage's target (bisection
  // over trial compressions, each from the state at the start of the stage, which is restored
  // afterwards). `trials` and `note` report the search. Returns 0 if the observer stopped.
  double SearchPreparationFriction(const StageDef& s, BiaxialObserver* obs, int* trials,
                                   std::string* note);
  double SolidFraction() const;  // Phi now: disk area over box area [-]
  bool RunCyclic(const StageDef& s, BiaxialObserver* obs);
  bool RunHold(const StageDef& s, BiaxialObserver* obs);
  // Strain-controlled loading: the top wall is prescribed (dem::WallMotion::kPrescribed) at the
  // velocity eps_a' H0, H0 the box height at the stage start, reached linearly over the first
  // hundredth of the stage, until the axial strain is axial_strain; sigma_1 = P0 by the servo. A sample every 1/samples of the steps
  // (ten times denser over the first hundredth), recorded as a MonotonicPoint; a checkpoint
  // every tenth of the stage (unless
  // output.checkpoint_every_cycles = 0: only at its end).
  bool RunMonotonic(const StageDef& s, BiaxialObserver* obs);
  // A laboratory protocol table replayed (protocol_stage.h): per sequence a ramp to its rest
  // state, then its cycles of a haversine pulse and a rest on the top wall, sigma_1 = sigma3 by
  // the servo. A ProtocolCycle per cycle; a checkpoint every output.checkpoint_every_cycles
  // cycles; the stage ends early, at the end of a cycle, when the permanent axial strain exceeds
  // max_permanent_strain (T 307).
  bool RunProtocol(const StageDef& s, BiaxialObserver* obs);
  // The top wall's motion for the stage under way: prescribed in a monotonic stage, else mobile
  // (stress-controlled). Set whenever the stage changes and before a restore (the motion is
  // part of the world's checkpoint fingerprint).
  void UseStageWalls();
  // Ends the stage under way; `prep` carries a compression's preparation fields.
  void EndStage(const std::string& how, BiaxialObserver* obs, const StageEnd* prep = nullptr);
  void TakeSample(BiaxialObserver* obs);
  void CheckHealth() const;
  // Kinetic-energy growth without a load increase (compression and hold stages, where the
  // applied stresses are constant): see kKineticGrowthFactor in dem/biaxial/driver.cc.
  void CheckKineticGrowth();
  bool Equilibrated(const EquilibriumDef& until, std::string* status) const;
  // The time step of the stage under way [t_s] (StageDef::dt or numerics.dt), and putting it
  // into the world.
  double StageDt() const;
  // The stage under way (the last one once all are done): StageDt and the integrator read it.
  std::size_t StageIndex() const;
  void UseStageNumerics();
  void RestoreImpl(std::istream& in, double saved_dt);  // saved_dt [t_s]; 0 = the stage's own

  BiaxialDef def_;
  std::unique_ptr<dem::World> world_;
  double t_s_ = 0, p0_ = 0, solid_area_ = 0, mean_mass_ = 0;
  double initial_lx_ = 0, initial_ly_ = 0;
  // --- state saved in checkpoints
  int stage_ = 0;                  // stage under way
  std::int64_t stage_step_ = 0;    // steps done in it
  std::int64_t stage_start_step_ = 0;
  bool cyclic_started_ = false;    // L0 taken
  double l0x_ = 0, l0y_ = 0;
  std::vector<CycleRecord> cycles_;
  std::vector<StageEnd> stage_ends_;
  std::unique_ptr<CycleAccumulator> acc_;
  double mono_h0_ = 0, mono_w0_ = 0;  // the box at the start of the monotonic stage [m]
  std::vector<MonotonicPoint> monotonic_;
  double proto_h0_ = 0;  // the box height at the start of the protocol stage [m]
  std::unique_ptr<ProtocolAccumulator> proto_acc_;
  std::vector<ProtocolCycle> protocol_;
  // --- not saved: the kinetic-growth guard's last check (re-taken after a restore)
  bool ke_ref_valid_ = false;
  double ke_ref_kinetic_ = 0, ke_ref_elastic_ = 0, ke_ref_work_ = 0, ke_ref_t_ = 0;
};

}  // namespace biaxial
