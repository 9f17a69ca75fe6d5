#include "app/formats/scene_file.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "app/io/version.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/yaml_reader.h"

namespace app {

namespace {

using rio::Range;
using rio::YamlNode;

lab::EquilibriumDef ReadUntil(const YamlNode& n, lab::EquilibriumDef d) {
  if (!n.IsDefined()) return d;
  d.kinetic_energy_ratio = n.Double("kinetic_energy_ratio", d.kinetic_energy_ratio, Range::Positive());
  d.wall_stress_error = n.Double("wall_stress_error", d.wall_stress_error, Range::Positive());
  d.unbalanced_force = n.Double("unbalanced_force", d.unbalanced_force, Range::Positive());
  d.max_time = n.Double("max_time", d.max_time, Range::Positive());
  d.check_every = n.Double("check_every", d.check_every, Range::Positive());
  n.Finish();
  return d;
}

lab::PreparationDef ReadPreparation(const YamlNode& n, lab::PreparationDef d) {
  if (!n.IsDefined()) return d;
  d.friction = n.Double("friction", d.friction, Range::Between(0, 100));
  d.solid_fraction = n.Double("solid_fraction", d.solid_fraction, Range{0.0, 1.0, true, true});
  d.tolerance = n.Double("tolerance", d.tolerance, Range{0.0, 0.1, true, true});
  d.friction_min = n.Double("friction_min", d.friction_min, Range::Positive());
  d.friction_max = n.Double("friction_max", d.friction_max, Range::Between(0, 100));
  d.max_trials = static_cast<int>(n.Int("max_trials", d.max_trials, Range::Between(3, 100)));
  n.Finish();
  if (!d.active()) n.Error("give friction or solid_fraction (docs/scenes.md, Sample preparation)");
  return d;
}

lab::StageDef ReadStage(const YamlNode& n) {
  lab::StageDef s;
  const std::string type = n.Enum("type", "", {"compression", "cyclic", "hold"});
  if (!n.Has("type")) n.Error("missing required key 'type' (compression, cyclic or hold)");
  s.name = n.String("name", type);
  s.dt = n.Double("dt", 0.0, Range::AtLeast(0.0));  // [t_s]; 0 = numerics.dt
  if (type == "compression") {
    s.kind = lab::StageKind::kCompression;
    s.until = ReadUntil(n.Child("until"), s.until);
    s.preparation = ReadPreparation(n.Child("preparation"), s.preparation);
  } else if (type == "cyclic") {
    s.kind = lab::StageKind::kCyclic;
    s.dsigma = n.RequiredDouble("dsigma", Range::Above(0.0));
    s.period = n.RequiredDouble("period", Range::Positive());
    s.cycles = static_cast<int>(n.RequiredInt("cycles", Range::AtLeast(1)));
  } else if (type == "hold") {
    s.kind = lab::StageKind::kHold;
    s.duration = n.RequiredDouble("duration", Range::Positive());
  }
  n.Finish();
  return s;
}

// An enum-valued key read through the enum's string table (dem/enum_names.h): the default is
// `def`, and a value not in the table is reported with the table's names.
template <typename E, std::size_t N>
E EnumKey(const YamlNode& node,
          const std::string& key,
          E def,
          const std::array<dem::EnumName<E>, N>& table) {
  const std::string name =
      node.Enum(key, std::string(dem::NameOf(table, def)), dem::NamesOf(table));
  return dem::ValueOf(table, name).value_or(def);
}

lab::BiaxialDef FromYaml(rio::YamlFile& file, const std::string& base_dir) {
  file.RefuseNullValues();
  lab::BiaxialDef d;
  YamlNode root = file.Root();
  if (!root.IsMap()) {
    root.Error("a scene is a map of keys (name, seed, sample, material, numerics, walls, "
               "loading, output, analysis)");
    file.ThrowIfErrors();
  }
  d.name = root.String("name", d.name);
  d.seed = static_cast<std::uint64_t>(root.Int64("seed", 1, Range::Between(0, 4294967295.0)));

  const YamlNode sm = root.Child("sample");
  lab::SampleDef& s = d.sample;
  s.particles = static_cast<int>(sm.Int("particles", s.particles, Range::Between(2, 1e7)));
  s.mean_radius = sm.Double("mean_radius", s.mean_radius, Range::Positive());
  s.radius_relative_std = sm.Double("radius_relative_std", s.radius_relative_std,
                                    Range::Between(0, 1));
  s.radius_min = sm.Double("radius_min", s.radius_min, Range::Between(1e-3, 1));
  s.radius_max = sm.Double("radius_max", s.radius_max, Range::Between(1, 100));
  s.initial_solid_fraction = sm.Double("initial_solid_fraction", s.initial_solid_fraction,
                                       Range{0.0, 0.55, true, false});
  s.aspect_ratio = sm.Double("aspect_ratio", s.aspect_ratio, Range::Positive());
  s.density = sm.Double("density", s.density, Range::Positive());
  s.thickness = sm.Double("thickness", s.thickness, Range::Positive());
  s.particle_file = sm.String("file", "");
  if (!s.particle_file.empty() && std::filesystem::path(s.particle_file).is_relative()) {
    s.particle_file = (std::filesystem::path(base_dir) / s.particle_file).string();
  }
  sm.Finish();

  const YamlNode mt = root.Child("material");
  lab::MaterialDef& m = d.material;
  m.normal_law = EnumKey(mt, "normal_law", m.normal_law, dem::kNormalLawNames);
  m.kn = mt.Double("kn", m.kn, Range::Positive());
  m.kt_over_kn = mt.Double("kt_over_kn", m.kt_over_kn, Range::Between(0, 100));
  m.friction = mt.Double("friction", m.friction, Range::Between(0, 100));
  m.normal_damping_time = mt.Double("normal_damping_time", m.normal_damping_time, Range::AtLeast(0));
  m.tangential_damping_time =
      mt.Double("tangential_damping_time", m.tangential_damping_time, Range::AtLeast(0));
  m.wall_damping_time = mt.Double("wall_damping_time", m.wall_damping_time, Range::AtLeast(0));
  mt.Finish();

  const YamlNode nm = root.Child("numerics");
  d.numerics.integrator =
      EnumKey(nm, "integrator", d.numerics.integrator, dem::kIntegratorTypeNames);
  d.numerics.dt = nm.Double("dt", d.numerics.dt, Range::Positive());
  d.numerics.skin = nm.Double("skin", d.numerics.skin, Range::Positive());
  nm.Finish();

  const YamlNode wl = root.Child("walls");
  d.walls.mass = wl.Double("mass", d.walls.mass, Range::Positive());
  d.walls.damping_time = wl.Double("damping_time", d.walls.damping_time, Range::Positive());
  wl.Finish();

  const YamlNode ld = root.Child("loading");
  d.p0_over_kn = ld.Double("P0_over_kn", d.p0_over_kn, Range{0.0, 0.1, true, false});
  const YamlNode stages = ld.Child("stages");
  if (stages.IsDefined()) {
    for (const YamlNode& st : stages.Items()) d.stages.push_back(ReadStage(st));
    if (stages.IsSequence() && d.stages.empty()) stages.Error("at least one stage is needed");
  } else {
    d.stages = lab::DefaultBiaxial().stages;
  }
  ld.Finish();

  const YamlNode out = root.Child("output");
  lab::OutputDef& o = d.output;
  o.samples_per_cycle =
      static_cast<int>(out.Int("samples_per_cycle", o.samples_per_cycle, Range::Between(8, 1e6)));
  o.sample_interval = out.Double("sample_interval", o.sample_interval, Range::Positive());
  o.checkpoint_every_cycles = static_cast<int>(
      out.Int("checkpoint_every_cycles", o.checkpoint_every_cycles, Range::Between(0, 1e9)));
  o.particle_displacements = out.Bool("particle_displacements", o.particle_displacements);
  o.contact_displacements = out.Bool("contact_displacements", o.contact_displacements);
  o.mobilised_angle_histogram = out.Bool("mobilised_angle_histogram", o.mobilised_angle_histogram);
  o.vtk_every_cycles =
      static_cast<int>(out.Int("vtk_every_cycles", o.vtk_every_cycles, Range::Between(0, 1e9)));
  o.plots = out.Bool("plots", o.plots);
  out.Finish();

  const YamlNode an = root.Child("analysis");
  d.analysis.shakedown_rate = an.Double("shakedown_rate", d.analysis.shakedown_rate, Range::AtLeast(0));
  d.analysis.min_steady_cycles = static_cast<int>(
      an.Int("min_steady_cycles", d.analysis.min_steady_cycles, Range::Between(3, 1e9)));
  d.analysis.max_decay_exponent =
      an.Double("max_decay_exponent", d.analysis.max_decay_exponent, Range::Positive());
  an.Finish();

  // `program` is written into scene.resolved.yaml; accept it on the way back in.
  const YamlNode prog = root.Child("program");
  if (prog.IsDefined()) {
    prog.String("name", "");
    prog.String("version", "");
    prog.Finish();
  }
  root.Finish();
  file.ThrowIfErrors();

  // Physics checks, reported at the line of the key they concern where it is in the file.
  for (const std::string& problem : d.Validate()) {
    const std::string key = problem.substr(0, problem.find(':'));
    YamlNode at = root;
    std::string rest = key;
    // Walk down the key path as far as the file has it, for the line number.
    while (!rest.empty()) {
      const std::size_t dot = rest.find('.');
      std::string head = rest.substr(0, dot);
      int index = -1;
      const std::size_t br = head.find('[');
      if (br != std::string::npos) {
        index = std::stoi(head.substr(br + 1));
        head = head.substr(0, br);
      }
      YamlNode next = at.Child(head);
      if (!next.IsDefined()) break;
      if (index >= 0) {
        const auto items = next.Items();
        if (index >= static_cast<int>(items.size())) break;
        next = items[static_cast<std::size_t>(index)];
      }
      at = next;
      rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
    }
    file.diagnostics().Add(file.name(), at.line(), at.column(), key,
                           problem.substr(problem.find(':') + 2));
  }
  file.ThrowIfErrors();
  return d;
}

}  // namespace

lab::BiaxialDef ParseScene(const std::string& text, const std::string& name) {
  rio::YamlFile file = rio::YamlFile::FromString(text, name);
  return FromYaml(file, ".");
}

lab::BiaxialDef ReadScene(const std::string& path) {
  rio::YamlFile file = rio::YamlFile::Load(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return FromYaml(file, dir.empty() ? "." : dir);
}

std::string ResolvedSceneYaml(const lab::BiaxialDef& d) {
  using rio::FormatDouble;
  YAML::Emitter e;
  auto num = [&](const char* key, double v) { e << YAML::Key << key << YAML::Value << FormatDouble(v); };
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << d.name;
  e << YAML::Key << "seed" << YAML::Value << d.seed;
  e << YAML::Key << "sample" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "particles" << YAML::Value << d.sample.particles;
  num("mean_radius", d.sample.mean_radius);
  num("radius_relative_std", d.sample.radius_relative_std);
  num("radius_min", d.sample.radius_min);
  num("radius_max", d.sample.radius_max);
  num("initial_solid_fraction", d.sample.initial_solid_fraction);
  num("aspect_ratio", d.sample.aspect_ratio);
  num("density", d.sample.density);
  num("thickness", d.sample.thickness);
  if (!d.sample.particle_file.empty()) {
    e << YAML::Key << "file" << YAML::Value
      << std::filesystem::absolute(d.sample.particle_file).string();
  }
  e << YAML::EndMap;
  e << YAML::Key << "material" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "normal_law" << YAML::Value << std::string(dem::ToString(d.material.normal_law));
  num("kn", d.material.kn);
  num("kt_over_kn", d.material.kt_over_kn);
  num("friction", d.material.friction);
  num("normal_damping_time", d.material.normal_damping_time);
  num("tangential_damping_time", d.material.tangential_damping_time);
  num("wall_damping_time", d.material.wall_damping_time);
  e << YAML::EndMap;
  e << YAML::Key << "numerics" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "integrator" << YAML::Value << std::string(dem::ToString(d.numerics.integrator));
  num("dt", d.numerics.dt);
  num("skin", d.numerics.skin);
  e << YAML::EndMap;
  e << YAML::Key << "walls" << YAML::Value << YAML::BeginMap;
  num("mass", d.walls.mass);
  num("damping_time", d.walls.damping_time);
  e << YAML::EndMap;
  e << YAML::Key << "loading" << YAML::Value << YAML::BeginMap;
  num("P0_over_kn", d.p0_over_kn);
  e << YAML::Key << "stages" << YAML::Value << YAML::BeginSeq;
  for (const lab::StageDef& s : d.stages) {
    e << YAML::BeginMap;
    e << YAML::Key << "type" << YAML::Value << lab::ToString(s.kind);
    e << YAML::Key << "name" << YAML::Value << s.name;
    if (s.kind == lab::StageKind::kCompression) {
      e << YAML::Key << "until" << YAML::Value << YAML::BeginMap;
      num("kinetic_energy_ratio", s.until.kinetic_energy_ratio);
      num("wall_stress_error", s.until.wall_stress_error);
      num("unbalanced_force", s.until.unbalanced_force);
      num("max_time", s.until.max_time);
      num("check_every", s.until.check_every);
      e << YAML::EndMap;
      const lab::PreparationDef& pr = s.preparation;
      if (pr.active()) {  // only when the stage prepares the sample
        e << YAML::Key << "preparation" << YAML::Value << YAML::BeginMap;
        if (pr.friction > 0) num("friction", pr.friction);
        if (pr.solid_fraction > 0) {
          num("solid_fraction", pr.solid_fraction);
          num("tolerance", pr.tolerance);
          num("friction_min", pr.friction_min);
          num("friction_max", pr.friction_max);
          e << YAML::Key << "max_trials" << YAML::Value << pr.max_trials;
        }
        e << YAML::EndMap;
      }
    } else if (s.kind == lab::StageKind::kCyclic) {
      num("dsigma", s.dsigma);
      num("period", s.period);
      e << YAML::Key << "cycles" << YAML::Value << s.cycles;
    } else {
      num("duration", s.duration);
    }
    if (s.dt > 0) num("dt", s.dt);  // only when the stage has its own
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "samples_per_cycle" << YAML::Value << d.output.samples_per_cycle;
  num("sample_interval", d.output.sample_interval);
  e << YAML::Key << "checkpoint_every_cycles" << YAML::Value << d.output.checkpoint_every_cycles;
  e << YAML::Key << "particle_displacements" << YAML::Value << d.output.particle_displacements;
  e << YAML::Key << "contact_displacements" << YAML::Value << d.output.contact_displacements;
  e << YAML::Key << "mobilised_angle_histogram" << YAML::Value << d.output.mobilised_angle_histogram;
  e << YAML::Key << "vtk_every_cycles" << YAML::Value << d.output.vtk_every_cycles;
  e << YAML::Key << "plots" << YAML::Value << d.output.plots;
  e << YAML::EndMap;
  e << YAML::Key << "analysis" << YAML::Value << YAML::BeginMap;
  num("shakedown_rate", d.analysis.shakedown_rate);
  e << YAML::Key << "min_steady_cycles" << YAML::Value << d.analysis.min_steady_cycles;
  num("max_decay_exponent", d.analysis.max_decay_exponent);
  e << YAML::EndMap;
  e << YAML::Key << "program" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << "ratchet";
  e << YAML::Key << "version" << YAML::Value << Version();
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace app
