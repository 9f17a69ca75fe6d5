// The virtual biaxial test as plain data (Box2D-style Def structs): what the sample is, how the
// grains interact, how the walls and the loading protocol are set up, and what is measured.
// Paper Secs. II-IV; docs/design.md §§1-3. Nothing here parses files: app/formats/scene_file.cc fills these
// from a scene YAML, and tests or sweeps build them directly. Validate() is the physics check.
//
// Units. Lengths [m], masses [kg], times [s] unless a field says "[t_s]". Disks are cylinders of
// thickness `thickness` [m]; in 2D a stress is a force per length [N/m] like k_n, so P0/k_n is
// the dimensionless pressure (paper: 1e-4 ... 1e-2). The 3D-equivalent stress of a 2D stress s
// is s / thickness [Pa]. The characteristic time is t_s = sqrt(m_mean / k_n), m_mean the mass of
// a disk of the mean radius (docs/design.md §1: the paper's printed formula is a frequency).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/contact_law.h"    // dem::NormalLaw and its names
#include "dem/contact_model.h"  // dem::TangentialLaw and its names
#include "dem/integrator.h"     // dem::IntegratorType and its names

namespace biaxial {

// Largest step count of one stage (a duration / dt): far beyond any run that can finish, far
// below the int64 range it is counted in. Validate() refuses a stage above it.
constexpr double kMaxStageSteps = 1e12;
// Smallest fraction of the radius Gaussian the truncation [radius_min, radius_max] may keep.
constexpr double kMinRadiusAcceptance = 1e-3;

struct SampleDef {
  int particles = 400;                  // N
  double mean_radius = 1.0e-3;          // [m]
  double radius_relative_std = 0.2;     // std / mean of the Gaussian radii (docs/design.md §1)
  double radius_min = 0.5;              // truncation [mean radius]
  double radius_max = 1.5;              // truncation [mean radius]
  double initial_solid_fraction = 0.5;  // loose random placement; sizes the box
  double aspect_ratio = 1.0;            // box width / height
  double density = 2650.0;              // grain density [kg/m^3]
  double thickness = 1.0;               // disk thickness [m]: m = density thickness pi R^2
  std::string particle_file;            // CSV x, y, radius [m] (+ vx, vy, omega); replaces generation
};

struct MaterialDef {
  dem::NormalLaw normal_law = dem::NormalLaw::kOverlapArea;  // Eq. 3 ("area") or "hooke"
  // Eqs. 4-6 ("cundall-strack") or McNamara et al. 2008 ("path-independent"), dem/tangential_law.h;
  // not used when friction or kt_over_kn is 0.
  dem::TangentialLaw tangential_law = dem::TangentialLaw::kCundallStrack;
  double kn = 2.0e6;                     // normal stiffness k_n [N/m] (Eq. 3)
  double kt_over_kn = 0.33;              // tangential stiffness ratio k_t / k_n (Eq. 4)
  double friction = 0.1;                 // Coulomb coefficient mu (Eq. 5)
  // Rolling resistance mu_r [-] (dem/rolling_law.h): torque capped at mu_r R_r f_n; 0 = none.
  double rolling_friction = 0.0;
  double normal_damping_time = 400.0;    // 1 / gamma_n [t_s] (Eq. 8); 0 = no normal damping
  double tangential_damping_time = 80.0;  // 1 / gamma_t [t_s] (Eq. 8); 0 = no tangential damping
  double wall_damping_time = 400.0;      // 1 / gamma_b [t_s] (Eq. 9); 0 = none
};

struct NumericsDef {
  dem::IntegratorType integrator = dem::IntegratorType::kGear5;  // Eq. 10: "gear5" or "verlet"
  double dt = 0.05;     // time step [t_s]
  double skin = 0.2;    // Verlet skin [mean radius]
  // Threads of one run (dem::WorldDef::threads); 0 = auto, resolved by the caller: every core
  // for `ratchet simulate` (app/run/simulate.cc), 1 per member in a sweep; BiaxialTest itself
  // takes auto as 1. Results do not depend on it.
  int threads = 0;
  static constexpr int kMaxThreads = 1024;
};

// The two mobile walls (right: sigma_1, top: sigma_2) move under M_w x'' = F_target - F_grains -
// c_w x'. The left and bottom walls are fixed. The wall mass scales with the wall's length, so
// that the wall-on-packing frequency (about sqrt(k_n / mass m_mean)) does not grow with N:
// M_w = mass * m_mean * L / (2 r_mean), L the initial length of the wall.
struct WallDef {
  double mass = 0.5;             // [mean-disk masses per mean diameter of wall length]
  double damping_time = 100.0;   // M_w / c_w [t_s]
};

// Criteria that end an equilibrium stage; all must hold (docs/design.md §2).
struct EquilibriumDef {
  double kinetic_energy_ratio = 1.0e-4;  // E_kin / E_elastic
  double wall_stress_error = 2.0e-3;     // |sigma_wall - target| / P0 for each mobile wall
  double unbalanced_force = 2.0e-3;      // mean |net force on a grain| / mean contact force
  double max_time = 1.0e6;               // give up after this long [t_s] (a warning is logged)
  double check_every = 10.0;             // criteria are checked this often [t_s]
};

// Sample preparation in a compression stage (paper Sec. VI: Figs. 9(b), 10 and 11 start from
// packings of a stated solid fraction Phi). The sample is compressed to equilibrium at a
// preparation friction mu_p, then mu is switched to material.friction and the compression goes
// on to equilibrium again, so the test starts from a packing at rest under the test friction
// (docs/scenes.md, "Sample preparation"). A higher mu_p usually leaves a looser packing.
//  - friction > 0: mu_p given;
//  - solid_fraction > 0: mu_p searched in [friction_min, friction_max] (both ends, then bisection
//    in ln mu_p over trial compressions from the same loose sample) until Phi at the end of the stage is within
//    tolerance of the target, at most max_trials trials; the trial closest to the target is kept
//    and run again as the stage, so the run is the one `friction: mu_p` gives, bit for bit.
struct PreparationDef {
  double friction = 0.0;        // mu_p [-]; 0 = none (or searched)
  double solid_fraction = 0.0;  // target Phi at the end of the stage [-]; 0 = none
  double tolerance = 0.005;     // |Phi - target| accepted [-]
  double friction_min = 0.01;   // search range of mu_p [-]
  double friction_max = 2.0;
  int max_trials = 12;
  bool active() const { return friction > 0.0 || solid_fraction > 0.0; }
};

enum class StageKind { kCompression, kCyclic, kHold, kMonotonic, kProtocol };
std::string ToString(StageKind k);

// One row of a laboratory protocol table (AASHTO T 307 and the like; the scene reader fills it
// from data/protocols/*.yaml through app/formats/protocol.h). Stresses in the table's unit.
struct ProtocolRowDef {
  int sequence = 0;            // 0 = conditioning
  double sigma3 = 0.0;         // confining stress
  double sigma_max = 0.0;      // maximum axial (deviator) stress
  double sigma_cyclic = 0.0;   // cyclic deviator stress (the haversine's amplitude)
  double sigma_contact = 0.0;  // contact (seating) stress kept between pulses
  long cycles = 0;             // load applications the table asks for
};

// A protocol stage: the table replayed sequence by sequence (docs/scenes.md, "Protocol
// replay"). Each sequence starts with a linear ramp of `rest` from the previous sequence's rest
// state (P0, P0 before the first) to its own, then runs its cycles: sigma_1 = sigma3, sigma_2 =
// sigma3 + sigma_contact + sigma_cyclic sin^2(pi t / pulse) over the pulse, then sigma3 +
// sigma_contact over the rest. A table stress s is s / stress_scale in units of P0.
struct ProtocolStageDef {
  std::string source;  // the scene's `protocol`: a built-in name or a file path (for outputs)
  std::string name;    // the table's name ("AASHTO T 307 Table 1, base/subbase materials")
  std::string standard;      // the standard the table is from (for outputs)
  std::string check;         // what the table file says is to be checked against the standard
  std::string unit = "kPa";  // the table's stress unit
  std::vector<ProtocolRowDef> rows;
  int last_cycles_averaged = 5;   // M_R of a sequence: its last cycles (T 307: 5)
  double standard_load_s = 0.0;   // the standard's pulse [s] (0: the table does not say)
  double standard_rest_s = 0.0;   // the standard's rest between pulses [s]
  double relative_tolerance = 0.05;  // the table's tolerance on a stress (app/formats/protocol.h)
  double absolute_tolerance = 1.0;   // [unit]
  double stress_scale = 0.0;      // [unit]: the table stress that is P0 (required, > 0)
  double pulse = 0.0;             // the haversine pulse [t_s] (required)
  double rest = 0.0;              // rest after each pulse [t_s]; 0 = pulse * kDefaultRestFraction
  int cycles_per_sequence = 0;    // at most this many cycles per sequence; 0 = the table's
  // The test ends at the end of the cycle whose permanent axial strain exceeds this (T 307:
  // 5 %, from secondary sources like the tables).
  double max_permanent_strain = 0.05;

  // A rest of a quarter of the pulse: long against the walls' and contacts' damping times
  // (100 and 400 t_s by default) once the pulse is quasi-static (>= 3000 t_s), and 25 % on top
  // of the pulses where the standard's 0.9 s rest would cost 900 % (docs/scenes.md).
  static constexpr double kDefaultRestFraction = 0.25;
  double Rest() const { return rest > 0 ? rest : kDefaultRestFraction * pulse; }
  // The cycles run of a row: the table's, capped by cycles_per_sequence.
  long CyclesRun(const ProtocolRowDef& r) const {
    return cycles_per_sequence > 0 && cycles_per_sequence < r.cycles ? cycles_per_sequence
                                                                     : r.cycles;
  }
};

// One stage of the protocol: an ordered list of these is the test (STYLE Part 2 §2).
struct StageDef {
  StageKind kind = StageKind::kCompression;
  std::string name;          // for logs; defaults to the kind
  EquilibriumDef until;      // compression: isotropic sigma_1 = sigma_2 = P0 until equilibrium
  PreparationDef preparation;  // compression: a preparation friction or a target solid fraction
  // compression: the confining stress of both mobile walls rises linearly from 0 to P0 over this
  // time [t_s] before the equilibrium criteria are checked; 0 = P0 from the first step. A loose
  // start (Phi ~ 0.5) under the full P0 at once lets the walls gather momentum across the gap and
  // hit the packing hard: at P0/k_n of a few 1e-3 disks overlap beyond the 0.5 R guard
  // (docs/scenes.md, "Pressure ramp"). With a preparation friction the ramp is that of its
  // first phase (at mu_p); the phase at the test friction starts from P0.
  double ramp_time = 0.0;
  double dsigma = 0.14;      // cyclic: amplitude Delta sigma [P0] of Eq. 11
  double period = 2000.0;    // cyclic: t0 [t_s] of Eq. 11
  int cycles = 40;           // cyclic: number of cycles
  double duration = 100.0;   // hold: sigma_1 = sigma_2 = P0 for this long [t_s]
  // monotonic: the top wall moves at a constant velocity, eps_a' = strain_rate of the box
  // height at the stage start, until the axial strain reaches axial_strain; sigma_1 = P0 by the
  // servo (docs/scenes.md, "Monotonic loading").
  double strain_rate = 1.0e-6;  // axial strain rate eps_a' [1/t_s]
  double axial_strain = 0.1;    // compression-positive axial strain at the end of the stage [-]
  // rows of timeseries.csv (and points analysed) over the stage, evenly spaced, plus samples/10
  // over its first hundredth (for the initial tangent modulus)
  int samples = 1000;
  // The stage is quasi-static when the inertial number I = eps_a' d sqrt(rho / P) stays below
  // this (dem/biaxial/monotonic_analysis.h): a rate whose I at P0 exceeds it is refused, and a
  // run whose measured I exceeds it is warned about.
  double max_inertial_number = 1.0e-3;
  ProtocolStageDef protocol;  // protocol: the table replayed (docs/scenes.md, "Protocol replay")
  // Time step of this stage [t_s]; 0 = numerics.dt. The state carries over unchanged (both
  // integrators keep unscaled derivatives), so a compression at one dt can be cycled at
  // another: `ratchet study convergence` uses it to give every dt rung the same packing.
  double dt = 0.0;
  // Integrator of this stage; none = numerics.integrator. The state carries over at the change
  // (dem::Integrator::SwitchTo), so a packing compressed by one scheme can be cycled by the
  // other: `ratchet study convergence` uses it to give the dt rungs of both integrators the
  // scene's own packing (docs/numerics.md).
  std::optional<dem::IntegratorType> integrator;
};

struct OutputDef {
  int samples_per_cycle = 200;           // rows of timeseries.csv per loading cycle
  double sample_interval = 10.0;         // rows during compression and holds [t_s]
  int checkpoint_every_cycles = 5;       // checkpoint interval [cycles]; 0 = only at stage ends
  bool particle_displacements = false;   // per-cycle particle displacement field (Fig. 4)
  bool contact_displacements = false;    // contact material-point displacements (Fig. 3)
  bool mobilised_angle_histogram = false;  // |f_t| / f_n histogram at the last cycle
  int vtk_every_cycles = 0;              // VTK snapshot for ParaView every k cycles; 0 = none
  bool plots = true;                     // PNG plots with gnuplot
};

// Post-processing of the per-cycle table (docs/design.md §3).
struct AnalysisDef {
  // A steady |d gamma / dN| below this is shakedown [1/cycle]. The default is Werkmeister's
  // range-A bound (permanent strain between cycles 3000 and 5000 below 4.5e-5) per cycle,
  // 4.5e-5 / 2000, applied to the deviatoric strain (docs/validation.md).
  double shakedown_rate = 2.25e-8;
  int min_steady_cycles = 5;       // a steady window needs at least this many cycles
  // A rate whose decay exponent alpha (d gamma/dN ~ N^-alpha, dem/biaxial/rate_trend.h) is within
  // this of 0 by two standard errors is constant (ratcheting); one above it by two standard
  // errors is still falling (decaying). 0.2: the rate changes by less than 15 % per doubling of
  // the cycle count.
  double max_decay_exponent = 0.2;
};

struct BiaxialDef {
  std::string name = "biaxial";
  std::uint64_t seed = 1;
  double p0_over_kn = 1.0e-4;  // confining pressure P0 / k_n
  SampleDef sample;
  MaterialDef material;
  NumericsDef numerics;
  WallDef walls;
  std::vector<StageDef> stages;  // the protocol, in order
  OutputDef output;
  AnalysisDef analysis;

  // Derived quantities, all from the fields above.
  double MeanDiskMass() const;        // m_mean [kg]
  double CharacteristicTime() const;  // t_s = sqrt(m_mean / k_n) [s]
  double P0() const { return p0_over_kn * material.kn; }  // [N/m]
  double P0Pascal() const { return P0() / sample.thickness; }  // 3D-equivalent [Pa]
  // The time-step limit [t_s] that Validate() refuses above: the integrator's stability bound
  // (dem/stability.h) for the stiffest contact expected (a linear disk-wall contact, Eq. 9, or
  // a tangential spring on translation and rotation, about 3 k_t) on the lightest disk the
  // radius truncation allows or a mobile wall (`walls.mass` mean-disk masses on one k_n).
  double DtLimit() const { return DtLimit(numerics.integrator); }
  double DtLimit(dem::IntegratorType integrator) const;
  // The time step of stage k [t_s]: its own dt, or numerics.dt.
  double StageDt(std::size_t k) const { return stages[k].dt > 0 ? stages[k].dt : numerics.dt; }
  // The integrator of stage k: its own, or numerics.integrator.
  dem::IntegratorType StageIntegrator(std::size_t k) const {
    return stages[k].integrator.value_or(numerics.integrator);
  }

  // Physics and consistency checks (the shape of the input is checked by the reader). Each
  // problem is "key.path: must ..., got x"; empty when the scene can run. dt is checked against
  // the integrator's stability limit at the overlap P0 produces (lab/stability.h).
  std::vector<std::string> Validate() const;
};

// The fast default scene of `ratchet demo` and data/scenes/default.yaml: N = 400, Fig. 1
// parameters (Delta sigma = 0.14, P0 = 1e-4 k_n), a short t0.
BiaxialDef DefaultBiaxial();

}  // namespace biaxial
