// The scene file's schema: one table per section of every key that is a number or a flag, with
// its type (from the field it fills), valid range and meaning. The reader (ParseScene), the
// writer (ResolvedSceneYaml, scene.resolved.yaml) and the range checks of app/formats/
// scene_file.cc are generated from these tables, in table order; adding a numeric key is one row
// here (and one in docs/scenes.md). Defaults are not repeated: a key that is absent keeps the
// field's initialiser in dem/biaxial/definition.h (biaxial::DefaultBiaxial()), so the engine and the
// file cannot disagree.
//
// The keys that are not a number or a flag are read and written by hand in scene_file.cc and
// listed in kHandWrittenKeys: the label, the seed, the particle file (a path resolved against
// the scene's directory), the three enums (their spellings are the engine's string tables), the
// stage list and its common keys (type, name, dt, integrator), and the program block. A test
// (tests/app/formats/scene_file_test.cc) checks that the writer emits exactly the keys of the
// tables and of that list, that the reader reads them back, and that docs/scenes.md names each.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "app/io/range.h"
#include "dem/biaxial/definition.h"

namespace app::scene_schema {

// One key of a section whose value is the field `field` of the section's struct S.
template <typename S>
struct Key {
  const char* name;
  std::variant<double S::*, int S::*, bool S::*> field;  // the type of the key is the field's
  rio::Range range = rio::Range::Any();                  // not used for flags
  const char* doc = "";                                  // [units] meaning (docs/scenes.md)
  bool required = false;  // no default: the key must be given (the stage's own figures)
  // Written to scene.resolved.yaml only when this holds (nullptr: always).
  bool (*written)(const S&) = nullptr;
};

using rio::Range;
using biaxial::AnalysisDef;
using biaxial::BiaxialDef;
using biaxial::EquilibriumDef;
using biaxial::MaterialDef;
using biaxial::NumericsDef;
using biaxial::OutputDef;
using biaxial::PreparationDef;
using biaxial::ProtocolStageDef;
using biaxial::SampleDef;
using biaxial::StageDef;
using biaxial::WallDef;

// sample: (then `file`, by hand)
inline const std::vector<Key<SampleDef>>& SampleKeys() {
  static const std::vector<Key<SampleDef>> k = {
      {"particles", &SampleDef::particles, Range::Between(2, 1e7), "N"},
      {"mean_radius", &SampleDef::mean_radius, Range::Positive(), "[m] mean of the radii"},
      {"radius_relative_std", &SampleDef::radius_relative_std, Range::Between(0, 1),
       "standard deviation / mean of the radii"},
      {"radius_min", &SampleDef::radius_min, Range::Between(1e-3, 1),
       "[mean radii] truncation below"},
      {"radius_max", &SampleDef::radius_max, Range::Between(1, 100),
       "[mean radii] truncation above"},
      {"initial_solid_fraction", &SampleDef::initial_solid_fraction, Range{0.0, 0.55, true, false},
       "loose random placement; sizes the box"},
      {"aspect_ratio", &SampleDef::aspect_ratio, Range::Positive(), "box width / height"},
      {"density", &SampleDef::density, Range::Positive(), "[kg/m^3] grain density"},
      {"thickness", &SampleDef::thickness, Range::Positive(), "[m] disk thickness"},
  };
  return k;
}

// material: (after `normal_law` and `tangential_law`, by hand)
inline const std::vector<Key<MaterialDef>>& MaterialKeys() {
  // Written only when set, so that a scene without it resolves (and hashes) as before.
  static const auto rolling = [](const MaterialDef& m) { return m.rolling_friction > 0; };
  static const std::vector<Key<MaterialDef>> k = {
      {"kn", &MaterialDef::kn, Range::Positive(), "[N/m] normal stiffness k_n"},
      {"kt_over_kn", &MaterialDef::kt_over_kn, Range::Between(0, 100),
       "tangential stiffness ratio (Eq. 4)"},
      {"friction", &MaterialDef::friction, Range::Between(0, 100), "Coulomb mu (Eq. 5)"},
      {"rolling_friction", &MaterialDef::rolling_friction, Range::Between(0, 100),
       "rolling resistance mu_r: torque capped at mu_r R_r f_n (dem/rolling_law.h); 0 = none",
       false, +rolling},
      {"normal_damping_time", &MaterialDef::normal_damping_time, Range::AtLeast(0),
       "[t_s] 1/gamma_n of Eq. 8; 0 = none"},
      {"tangential_damping_time", &MaterialDef::tangential_damping_time, Range::AtLeast(0),
       "[t_s] 1/gamma_t of Eq. 8; 0 = none"},
      {"wall_damping_time", &MaterialDef::wall_damping_time, Range::AtLeast(0),
       "[t_s] 1/gamma_b of Eq. 9; 0 = none"},
  };
  return k;
}

// numerics: (after `integrator`, by hand)
inline const std::vector<Key<NumericsDef>>& NumericsKeys() {
  static const std::vector<Key<NumericsDef>> k = {
      {"dt", &NumericsDef::dt, Range::Positive(), "[t_s] time step"},
      {"skin", &NumericsDef::skin, Range::Positive(), "[mean radii] Verlet-list skin"},
  };
  return k;
}

// walls:
inline const std::vector<Key<WallDef>>& WallsKeys() {
  static const std::vector<Key<WallDef>> k = {
      {"mass", &WallDef::mass, Range::Positive(),
       "[mean-disk masses per mean diameter of wall length] mass of a mobile wall"},
      {"damping_time", &WallDef::damping_time, Range::Positive(),
       "[t_s] M_w / c_w of the wall's dashpot"},
  };
  return k;
}

// loading: (then `stages`, by hand)
inline const std::vector<Key<BiaxialDef>>& LoadingKeys() {
  static const std::vector<Key<BiaxialDef>> k = {
      {"P0_over_kn", &BiaxialDef::p0_over_kn, Range{0.0, 0.1, true, false},
       "confining pressure P0 / k_n"},
  };
  return k;
}

// loading.stages[i].until: (a compression stage's equilibrium criteria)
inline const std::vector<Key<EquilibriumDef>>& UntilKeys() {
  static const std::vector<Key<EquilibriumDef>> k = {
      {"kinetic_energy_ratio", &EquilibriumDef::kinetic_energy_ratio, Range::Positive(),
       "E_kin / E_elastic"},
      {"wall_stress_error", &EquilibriumDef::wall_stress_error, Range::Positive(),
       "|sigma_wall / P0 - 1| of each mobile wall"},
      {"unbalanced_force", &EquilibriumDef::unbalanced_force, Range::Positive(),
       "mean |net force on a grain| / mean contact force"},
      {"max_time", &EquilibriumDef::max_time, Range::Positive(), "[t_s] the stage ends after"},
      {"check_every", &EquilibriumDef::check_every, Range::Positive(),
       "[t_s] criteria are checked this often"},
  };
  return k;
}

// loading.stages[i].preparation: (written only when the stage prepares the sample)
inline const std::vector<Key<PreparationDef>>& PreparationKeys() {
  static const auto given = [](const PreparationDef& p) { return p.friction > 0; };
  static const auto searched = [](const PreparationDef& p) { return p.solid_fraction > 0; };
  static const std::vector<Key<PreparationDef>> k = {
      {"friction", &PreparationDef::friction, Range::Between(0, 100),
       "mu_p of the preparation", false, +given},
      {"solid_fraction", &PreparationDef::solid_fraction, Range{0.0, 1.0, true, true},
       "target Phi: mu_p is searched", false, +searched},
      {"tolerance", &PreparationDef::tolerance, Range{0.0, 0.1, true, true},
       "|Phi - target| accepted", false, +searched},
      {"friction_min", &PreparationDef::friction_min, Range::Positive(),
       "search range of mu_p, below", false, +searched},
      {"friction_max", &PreparationDef::friction_max, Range::Between(0, 100),
       "search range of mu_p, above", false, +searched},
      {"max_trials", &PreparationDef::max_trials, Range::Between(3, 100),
       "trial compressions at most", false, +searched},
  };
  return k;
}

// loading.stages[i] of type compression: (besides `until` and `preparation`)
inline const std::vector<Key<StageDef>>& CompressionKeys() {
  static const auto ramped = [](const StageDef& s) { return s.ramp_time > 0; };
  static const std::vector<Key<StageDef>> k = {
      {"ramp_time", &StageDef::ramp_time, Range::AtLeast(0),
       "[t_s] P0 rises linearly from 0 over this time; 0 = at once", false, +ramped},
  };
  return k;
}

// loading.stages[i] of type cyclic: (Eq. 11)
inline const std::vector<Key<StageDef>>& CyclicKeys() {
  static const std::vector<Key<StageDef>> k = {
      {"dsigma", &StageDef::dsigma, Range::Above(0.0), "[P0] amplitude Delta sigma", true},
      {"period", &StageDef::period, Range::Positive(), "[t_s] period t0", true},
      {"cycles", &StageDef::cycles, Range::AtLeast(1), "number of cycles", true},
  };
  return k;
}

// loading.stages[i] of type hold:
inline const std::vector<Key<StageDef>>& HoldKeys() {
  static const std::vector<Key<StageDef>> k = {
      {"duration", &StageDef::duration, Range::Positive(), "[t_s] sigma1 = sigma2 = P0 for", true},
  };
  return k;
}

// loading.stages[i] of type monotonic: (strain-controlled; docs/scenes.md, "Monotonic loading")
inline const std::vector<Key<StageDef>>& MonotonicKeys() {
  static const std::vector<Key<StageDef>> k = {
      {"strain_rate", &StageDef::strain_rate, Range::Above(0.0),
       "[1/t_s] axial strain rate of the top wall", true},
      {"axial_strain", &StageDef::axial_strain, Range{0.0, 1.0, true, true},
       "axial strain at the end of the stage", true},
      {"samples", &StageDef::samples, Range::Between(20, 1e7), "rows of timeseries.csv over the stage"},
      {"max_inertial_number", &StageDef::max_inertial_number, Range{0.0, 1.0, true, false},
       "quasi-static bound on I = eps_a' d sqrt(rho / P)"},
  };
  return k;
}

// loading.stages[i] of type protocol: (after `protocol`, by hand; docs/scenes.md, "Protocol
// replay")
inline const std::vector<Key<ProtocolStageDef>>& ProtocolKeys() {
  static const std::vector<Key<ProtocolStageDef>> k = {
      {"stress_scale", &ProtocolStageDef::stress_scale, Range::Above(0.0),
       "[the table's unit] the table stress that is P0", true},
      {"pulse", &ProtocolStageDef::pulse, Range::Above(0.0), "[t_s] the haversine pulse", true},
      {"rest", &ProtocolStageDef::rest, Range::AtLeast(0),
       "[t_s] rest after each pulse; 0 = a quarter of the pulse"},
      {"cycles_per_sequence", &ProtocolStageDef::cycles_per_sequence, Range::Between(0, 1e9),
       "at most this many cycles per sequence; 0 = the table's"},
      {"max_permanent_strain", &ProtocolStageDef::max_permanent_strain,
       Range{0.0, 1.0, true, true}, "the test ends above this permanent axial strain (T 307: 5 %)"},
  };
  return k;
}

// output:
inline const std::vector<Key<OutputDef>>& OutputKeys() {
  static const std::vector<Key<OutputDef>> k = {
      {"samples_per_cycle", &OutputDef::samples_per_cycle, Range::Between(8, 1e6),
       "rows of timeseries.csv per loading cycle"},
      {"sample_interval", &OutputDef::sample_interval, Range::Positive(),
       "[t_s] row interval during compression and holds"},
      {"checkpoint_every_cycles", &OutputDef::checkpoint_every_cycles, Range::Between(0, 1e9),
       "[cycles] checkpoint interval; 0 = only at stage ends"},
      {"particle_displacements", &OutputDef::particle_displacements, Range::Any(),
       "displacement of every particle over the last cycle (Fig. 4)"},
      {"contact_displacements", &OutputDef::contact_displacements, Range::Any(),
       "material-point displacements at contacts over the last cycle (Fig. 3)"},
      {"mobilised_angle_histogram", &OutputDef::mobilised_angle_histogram, Range::Any(),
       "histogram of |f_t| / f_n at the end of the last cycle"},
      {"vtk_every_cycles", &OutputDef::vtk_every_cycles, Range::Between(0, 1e9),
       "[cycles] VTK snapshot interval; 0 = none"},
      {"plots", &OutputDef::plots, Range::Any(), "PNG plots with gnuplot"},
  };
  return k;
}

// analysis:
inline const std::vector<Key<AnalysisDef>>& AnalysisKeys() {
  static const std::vector<Key<AnalysisDef>> k = {
      {"shakedown_rate", &AnalysisDef::shakedown_rate, Range::AtLeast(0),
       "[1/cycle] a steady rate below this is shakedown"},
      {"min_steady_cycles", &AnalysisDef::min_steady_cycles, Range::Between(3, 1e9),
       "[cycles] shortest steady window"},
      {"max_decay_exponent", &AnalysisDef::max_decay_exponent, Range::Positive(),
       "tolerance on the decay exponent of the strain rate"},
  };
  return k;
}

// The keys scene_file.cc reads and writes by hand (see the top of this file), as key paths
// ("loading.stages[].type" for a key of every stage).
inline const std::vector<std::string>& HandWrittenKeys() {
  static const std::vector<std::string> k = {
      "name", "seed", "sample.file", "material.normal_law", "material.tangential_law",
      "numerics.integrator", "numerics.threads",
      "loading.stages", "loading.stages[].type", "loading.stages[].name", "loading.stages[].dt",
      "loading.stages[].integrator",
      "loading.stages[].until", "loading.stages[].preparation", "loading.stages[].protocol",
      "program.name",
      "program.version"};
  return k;
}

// Every key path of the tables ("sample.particles", "loading.stages[].until.max_time", ...).
inline std::vector<std::string> TableKeyPaths() {
  std::vector<std::string> out;
  auto add = [&out](const std::string& prefix, const auto& keys) {
    for (const auto& key : keys) out.push_back(prefix + key.name);
  };
  add("sample.", SampleKeys());
  add("material.", MaterialKeys());
  add("numerics.", NumericsKeys());
  add("walls.", WallsKeys());
  add("loading.", LoadingKeys());
  add("loading.stages[].until.", UntilKeys());
  add("loading.stages[].preparation.", PreparationKeys());
  add("loading.stages[].", CompressionKeys());
  add("loading.stages[].", CyclicKeys());
  add("loading.stages[].", HoldKeys());
  add("loading.stages[].", MonotonicKeys());
  add("loading.stages[].", ProtocolKeys());
  add("output.", OutputKeys());
  add("analysis.", AnalysisKeys());
  return out;
}

}  // namespace app::scene_schema
