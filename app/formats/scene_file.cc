#include "app/formats/scene_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <type_traits>
#include <variant>

#include "app/io/version.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/yaml_reader.h"
#include "app/formats/protocol.h"
#include "app/formats/scene_schema.h"

namespace app {

namespace {

using rio::Range;
using rio::YamlNode;

namespace schema = scene_schema;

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

// The keys of one schema table from the map `n` into `s`, in table order; an absent key keeps
// the field's value (its default), a required one is reported missing.
template <typename S>
void ReadKeys(const YamlNode& n, const std::vector<schema::Key<S>>& keys, S* s) {
  for (const schema::Key<S>& k : keys) {
    std::visit(
        [&](auto field) {
          using T = std::remove_reference_t<decltype(s->*field)>;
          if constexpr (std::is_same_v<T, bool>) {
            s->*field = n.Bool(k.name, s->*field);
          } else if constexpr (std::is_same_v<T, int>) {
            s->*field = k.required ? n.RequiredInt(k.name, k.range)
                                   : n.Int(k.name, s->*field, k.range);
          } else {
            s->*field = k.required ? n.RequiredDouble(k.name, k.range)
                                   : n.Double(k.name, s->*field, k.range);
          }
        },
        k.field);
  }
}

// The section `key` of the root: the table's keys, then the section is finished (unknown keys
// reported).
template <typename S>
void ReadSection(const YamlNode& root, const char* key, const std::vector<schema::Key<S>>& keys,
                 S* s) {
  const YamlNode n = root.Child(key);
  ReadKeys(n, keys, s);
  n.Finish();
}

biaxial::EquilibriumDef ReadUntil(const YamlNode& n, biaxial::EquilibriumDef d) {
  if (!n.IsDefined()) return d;
  ReadKeys(n, schema::UntilKeys(), &d);
  n.Finish();
  return d;
}

biaxial::PreparationDef ReadPreparation(const YamlNode& n, biaxial::PreparationDef d) {
  if (!n.IsDefined()) return d;
  ReadKeys(n, schema::PreparationKeys(), &d);
  n.Finish();
  if (!d.active()) n.Error("give friction or solid_fraction (docs/scenes.md, Sample preparation)");
  return d;
}

// The table of a protocol stage: `protocol` names a built-in table (app/formats/protocol.h) or a
// protocol file, relative to the scene's directory; a table that cannot be read is reported at
// the key with the reader's reasons.
void ReadProtocolTable(const YamlNode& n, const std::string& base_dir,
                       biaxial::ProtocolStageDef* p) {
  std::string names;
  for (const std::string& b : records::BuiltInProtocolNames()) names += (names.empty() ? "" : ", ") + b;
  if (!n.Has("protocol")) {
    n.Error("missing required key 'protocol' (a built-in table: " + names +
            "; or a protocol file, data/protocols format)");
    return;
  }
  const YamlNode k = n.Child("protocol");
  const std::string v = k.AsString();
  const auto built_in = records::BuiltInProtocolNames();
  const bool is_built_in = std::find(built_in.begin(), built_in.end(), v) != built_in.end();
  std::filesystem::path path(v);
  if (!is_built_in && path.is_relative()) path = std::filesystem::path(base_dir) / path;
  records::Protocol t;
  try {
    t = is_built_in ? records::BuiltInProtocol(v) : records::ReadProtocol(path.string());
  } catch (const rio::InputError& e) {
    k.Error("cannot read the protocol '" + v + "' (built-in tables: " + names + "): " + e.what());
    return;
  }
  p->source = is_built_in ? v : std::filesystem::absolute(path).lexically_normal().string();
  p->name = t.name;
  p->standard = t.standard;
  p->check = t.check;
  p->unit = std::string(models::ToString(t.unit));
  p->last_cycles_averaged = t.last_cycles_averaged;
  p->relative_tolerance = t.relative_tolerance;
  p->absolute_tolerance = t.absolute_tolerance;
  if (t.pulse) {
    p->standard_load_s = t.pulse->load_s;
    p->standard_rest_s = t.pulse->rest_s;
  }
  p->rows.clear();
  for (const records::ProtocolSequence& q : t.sequences) {
    p->rows.push_back({q.sequence, q.sigma3, q.sigma_max, q.sigma_cyclic, q.sigma_contact, q.cycles});
  }
}

biaxial::StageDef ReadStage(const YamlNode& n, const std::string& base_dir) {
  biaxial::StageDef s;
  const std::string type =
      n.Enum("type", "", {"compression", "cyclic", "hold", "monotonic", "protocol"});
  if (!n.Has("type")) {
    n.Error("missing required key 'type' (compression, cyclic, hold, monotonic or protocol)");
  }
  s.name = n.String("name", type);
  s.dt = n.Double("dt", 0.0, Range::AtLeast(0.0));  // [t_s]; 0 = numerics.dt
  if (n.Has("integrator")) {  // none = numerics.integrator
    s.integrator = EnumKey(n, "integrator", dem::IntegratorType::kGear5, dem::kIntegratorTypeNames);
  }
  if (type == "compression") {
    s.kind = biaxial::StageKind::kCompression;
    s.until = ReadUntil(n.Child("until"), s.until);
    s.preparation = ReadPreparation(n.Child("preparation"), s.preparation);
    ReadKeys(n, schema::CompressionKeys(), &s);
  } else if (type == "cyclic") {
    s.kind = biaxial::StageKind::kCyclic;
    ReadKeys(n, schema::CyclicKeys(), &s);
  } else if (type == "hold") {
    s.kind = biaxial::StageKind::kHold;
    ReadKeys(n, schema::HoldKeys(), &s);
  } else if (type == "monotonic") {
    s.kind = biaxial::StageKind::kMonotonic;
    ReadKeys(n, schema::MonotonicKeys(), &s);
  } else if (type == "protocol") {
    s.kind = biaxial::StageKind::kProtocol;
    ReadProtocolTable(n, base_dir, &s.protocol);
    ReadKeys(n, schema::ProtocolKeys(), &s.protocol);
  }
  n.Finish();
  return s;
}

void ReadSample(const YamlNode& root, const std::string& base_dir, biaxial::SampleDef* s) {
  const YamlNode sm = root.Child("sample");
  ReadKeys(sm, schema::SampleKeys(), s);
  s->particle_file = sm.String("file", "");
  if (!s->particle_file.empty() && std::filesystem::path(s->particle_file).is_relative()) {
    s->particle_file = (std::filesystem::path(base_dir) / s->particle_file).string();
  }
  sm.Finish();
}

void ReadMaterial(const YamlNode& root, biaxial::MaterialDef* m) {
  const YamlNode mt = root.Child("material");
  m->normal_law = EnumKey(mt, "normal_law", m->normal_law, dem::kNormalLawNames);
  m->tangential_law =
      EnumKey(mt, "tangential_law", m->tangential_law, dem::kFrictionalTangentialLawNames);
  ReadKeys(mt, schema::MaterialKeys(), m);
  mt.Finish();
}

// numerics.threads: `auto` (0: one thread for now, docs/engine.md "Threads") or a whole
// number >= 1.
int ReadThreads(const YamlNode& nm, int def) {
  if (!nm.Has("threads")) return def;
  const YamlNode t = nm.Child("threads");
  const std::string v = t.IsScalar() ? t.AsString() : "";
  if (v == "auto") return 0;
  if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos) {
    t.Error("expected `auto` or a whole number of threads >= 1, got '" + v + "'");
    return def;
  }
  return t.AsInt(rio::Range::Between(1, biaxial::NumericsDef::kMaxThreads));
}

void ReadNumerics(const YamlNode& root, biaxial::NumericsDef* nd) {
  const YamlNode nm = root.Child("numerics");
  nd->integrator = EnumKey(nm, "integrator", nd->integrator, dem::kIntegratorTypeNames);
  nd->threads = ReadThreads(nm, nd->threads);
  ReadKeys(nm, schema::NumericsKeys(), nd);
  nm.Finish();
}

void ReadLoading(const YamlNode& root, const std::string& base_dir, biaxial::BiaxialDef* d) {
  const YamlNode ld = root.Child("loading");
  ReadKeys(ld, schema::LoadingKeys(), d);
  const YamlNode stages = ld.Child("stages");
  if (stages.IsDefined()) {
    for (const YamlNode& st : stages.Items()) d->stages.push_back(ReadStage(st, base_dir));
    if (stages.IsSequence() && d->stages.empty()) stages.Error("at least one stage is needed");
  } else {
    d->stages = biaxial::DefaultBiaxial().stages;
  }
  ld.Finish();
}

// BiaxialDef::Validate()'s physics checks, each reported at the line of the key it concerns
// ("loading.stages[1].period: ...") as far as the file has that key path.
void ReportPhysics(rio::YamlFile& file, const YamlNode& root, const biaxial::BiaxialDef& d) {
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
}

biaxial::BiaxialDef FromYaml(rio::YamlFile& file, const std::string& base_dir) {
  file.RefuseNullValues();
  biaxial::BiaxialDef d;
  YamlNode root = file.Root();
  if (!root.IsMap()) {
    root.Error("a scene is a map of keys (name, seed, sample, material, numerics, walls, "
               "loading, output, analysis)");
    file.ThrowIfErrors();
  }
  d.name = root.String("name", d.name);
  d.seed = static_cast<std::uint64_t>(root.Int64("seed", 1, Range::Between(0, 4294967295.0)));
  ReadSample(root, base_dir, &d.sample);
  ReadMaterial(root, &d.material);
  ReadNumerics(root, &d.numerics);
  ReadSection(root, "walls", schema::WallsKeys(), &d.walls);
  ReadLoading(root, base_dir, &d);
  ReadSection(root, "output", schema::OutputKeys(), &d.output);
  ReadSection(root, "analysis", schema::AnalysisKeys(), &d.analysis);

  // `program` is written into scene.resolved.yaml; accept it on the way back in.
  const YamlNode prog = root.Child("program");
  if (prog.IsDefined()) {
    prog.String("name", "");
    prog.String("version", "");
    prog.Finish();
  }
  root.Finish();
  file.ThrowIfErrors();
  ReportPhysics(file, root, d);
  file.ThrowIfErrors();
  return d;
}

// The keys of one schema table from `s`, in table order (numbers in the round-trip form of
// rio::FormatDouble), leaving out those the table writes only on a condition that fails.
template <typename S>
void WriteKeys(YAML::Emitter& e, const std::vector<schema::Key<S>>& keys, const S& s) {
  for (const schema::Key<S>& k : keys) {
    if (k.written != nullptr && !k.written(s)) continue;
    e << YAML::Key << k.name << YAML::Value;
    std::visit(
        [&](auto field) {
          using T = std::remove_cv_t<std::remove_reference_t<decltype(s.*field)>>;
          if constexpr (std::is_same_v<T, double>) {
            e << rio::FormatDouble(s.*field);
          } else {
            e << s.*field;
          }
        },
        k.field);
  }
}

// A section `key: {...}` holding one table's keys.
template <typename S>
void WriteSection(YAML::Emitter& e, const char* key, const std::vector<schema::Key<S>>& keys,
                  const S& s) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap;
  WriteKeys(e, keys, s);
  e << YAML::EndMap;
}

void WriteSample(YAML::Emitter& e, const biaxial::SampleDef& s) {
  e << YAML::Key << "sample" << YAML::Value << YAML::BeginMap;
  WriteKeys(e, schema::SampleKeys(), s);
  if (!s.particle_file.empty()) {
    e << YAML::Key << "file" << YAML::Value << std::filesystem::absolute(s.particle_file).string();
  }
  e << YAML::EndMap;
}

// `scene_integrator`: numerics.integrator (a stage's own is written only when it differs).
void WriteStage(YAML::Emitter& e, const biaxial::StageDef& s, dem::IntegratorType scene_integrator) {
  e << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << biaxial::ToString(s.kind);
  e << YAML::Key << "name" << YAML::Value << s.name;
  if (s.kind == biaxial::StageKind::kCompression) {
    WriteKeys(e, schema::CompressionKeys(), s);
    WriteSection(e, "until", schema::UntilKeys(), s.until);
    // only when the stage prepares the sample
    if (s.preparation.active()) {
      WriteSection(e, "preparation", schema::PreparationKeys(), s.preparation);
    }
  } else if (s.kind == biaxial::StageKind::kCyclic) {
    WriteKeys(e, schema::CyclicKeys(), s);
  } else if (s.kind == biaxial::StageKind::kMonotonic) {
    WriteKeys(e, schema::MonotonicKeys(), s);
  } else if (s.kind == biaxial::StageKind::kProtocol) {
    e << YAML::Key << "protocol" << YAML::Value << s.protocol.source;
    WriteKeys(e, schema::ProtocolKeys(), s.protocol);
  } else {
    WriteKeys(e, schema::HoldKeys(), s);
  }
  if (s.dt > 0) e << YAML::Key << "dt" << YAML::Value << rio::FormatDouble(s.dt);  // its own dt
  if (s.integrator && *s.integrator != scene_integrator) {
    e << YAML::Key << "integrator" << YAML::Value << std::string(dem::ToString(*s.integrator));
  }
  e << YAML::EndMap;
}

}  // namespace

biaxial::BiaxialDef ParseScene(const std::string& text, const std::string& name) {
  rio::YamlFile file = rio::YamlFile::FromString(text, name);
  return FromYaml(file, ".");
}

biaxial::BiaxialDef ReadScene(const std::string& path) {
  rio::YamlFile file = rio::YamlFile::Load(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return FromYaml(file, dir.empty() ? "." : dir);
}

biaxial::BiaxialDef ReadSceneOrDefault(const std::string& path_or_default) {
  return path_or_default == "default" ? ParseScene(DefaultSceneYaml(), "default scene")
                                      : ReadScene(path_or_default);
}

std::string ResolvedSceneYaml(const biaxial::BiaxialDef& d) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << d.name;
  e << YAML::Key << "seed" << YAML::Value << d.seed;
  WriteSample(e, d.sample);
  e << YAML::Key << "material" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "normal_law" << YAML::Value << std::string(dem::ToString(d.material.normal_law));
  // Written when it is not the default, so that the resolved scene of every existing run (its
  // checkpoints' scene hash, a sweep's resume check) is unchanged by the key's arrival.
  if (d.material.tangential_law != biaxial::MaterialDef{}.tangential_law) {
    e << YAML::Key << "tangential_law" << YAML::Value
      << std::string(dem::ToString(d.material.tangential_law));
  }
  WriteKeys(e, schema::MaterialKeys(), d.material);
  e << YAML::EndMap;
  e << YAML::Key << "numerics" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "integrator" << YAML::Value << std::string(dem::ToString(d.numerics.integrator));
  // Written when not `auto`: a number of threads changes no result (the run's scene hash
  // leaves it out, app/run/simulate.cc).
  if (d.numerics.threads > 0) e << YAML::Key << "threads" << YAML::Value << d.numerics.threads;
  WriteKeys(e, schema::NumericsKeys(), d.numerics);
  e << YAML::EndMap;
  WriteSection(e, "walls", schema::WallsKeys(), d.walls);
  e << YAML::Key << "loading" << YAML::Value << YAML::BeginMap;
  WriteKeys(e, schema::LoadingKeys(), d);
  e << YAML::Key << "stages" << YAML::Value << YAML::BeginSeq;
  for (const biaxial::StageDef& s : d.stages) WriteStage(e, s, d.numerics.integrator);
  e << YAML::EndSeq << YAML::EndMap;
  WriteSection(e, "output", schema::OutputKeys(), d.output);
  WriteSection(e, "analysis", schema::AnalysisKeys(), d.analysis);
  e << YAML::Key << "program" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << "ratchet";
  e << YAML::Key << "version" << YAML::Value << Version();
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace app
