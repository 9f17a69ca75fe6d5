#include "app/sweep/definition.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include "app/io/version.h"
#include "app/io/diagnostics.h"
#include "app/io/yaml_reader.h"
#include "app/formats/scene_file.h"

namespace app {

namespace fs = std::filesystem;

namespace {

using rio::Range;
using rio::YamlNode;

// One step of a key path: a map key, or a list index.
struct PathStep {
  std::string key;  // empty for an index
  int index = -1;
};

// "loading.stages[1].dsigma" -> loading, stages, [1], dsigma. False when malformed.
bool ParsePath(const std::string& path, std::vector<PathStep>* steps) {
  steps->clear();
  std::size_t i = 0;
  const std::size_t n = path.size();
  if (n == 0) return false;
  while (i < n) {
    std::size_t j = i;
    while (j < n && (std::isalnum(static_cast<unsigned char>(path[j])) || path[j] == '_')) ++j;
    if (j == i) return false;
    steps->push_back({path.substr(i, j - i), -1});
    i = j;
    while (i < n && path[i] == '[') {
      std::size_t k = i + 1;
      while (k < n && std::isdigit(static_cast<unsigned char>(path[k]))) ++k;
      if (k == i + 1 || k >= n || path[k] != ']' || k - i > 7) return false;
      steps->push_back({"", std::stoi(path.substr(i + 1, k - i - 1))});
      i = k + 1;
    }
    if (i < n) {
      if (path[i] != '.' || i + 1 == n) return false;
      ++i;
    }
  }
  return true;
}

// Writes `value` at `steps` in `root`, creating missing map keys (ParseScene then reports a key
// that is not in the scene schema). Returns "" or why the path cannot be followed.
std::string SetPath(YAML::Node root, const std::vector<PathStep>& steps, const YAML::Node& value) {
  YAML::Node at = root;
  std::string walked;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const PathStep& st = steps[s];
    const bool last = s + 1 == steps.size();
    if (st.index < 0) {
      if (at.IsDefined() && !at.IsNull() && !at.IsMap()) {
        return "'" + walked + "' is a " + (at.IsSequence() ? "list" : "value") +
               " in the scene, not a map of keys";
      }
      walked += (walked.empty() ? "" : ".") + st.key;
      if (last) {
        at[st.key] = YAML::Clone(value);
        return "";
      }
      YAML::Node next = at[st.key];
      at.reset(next);
    } else {
      if (!at.IsSequence()) {
        return "'" + walked + "' is not a list in the scene (an index [" +
               std::to_string(st.index) + "] needs one)";
      }
      if (st.index >= static_cast<int>(at.size())) {
        return "'" + walked + "' has " + std::to_string(at.size()) +
               " items in the base scene, no [" + std::to_string(st.index) + "]";
      }
      walked += "[" + std::to_string(st.index) + "]";
      if (last) {
        at[static_cast<std::size_t>(st.index)] = YAML::Clone(value);
        return "";
      }
      YAML::Node next = at[static_cast<std::size_t>(st.index)];
      at.reset(next);
    }
  }
  return "";
}

std::string Emit(const YAML::Node& n, bool flow = false) {
  YAML::Emitter e;
  if (flow) e << YAML::Flow;
  e << n;
  return e.c_str();
}

std::string ValueText(const YAML::Node& n) {
  return n.IsScalar() ? n.Scalar() : Emit(n, /*flow=*/true);
}

// `prefix` (a key path) is `path` or one of its ancestors.
bool IsPrefixPath(const std::string& prefix, const std::string& path) {
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

// A key written into the scene by the sweep: an override or an axis, with where it came from.
struct Edit {
  std::string key;
  std::vector<PathStep> steps;
  std::string where;  // "overrides.x.y" or "axes[2].key", for diagnostics
  int line = 0;
  int column = 0;
};

void MaybeAbsolute(const std::string& key,
                   const YAML::Node& value,
                   const std::string& base_dir,
                   YAML::Node* out) {
  // A relative particle file given in the sweep is relative to the sweep file.
  *out = value;
  if (key == "sample.file" && value.IsScalar() && fs::path(value.Scalar()).is_relative()) {
    *out = YAML::Node((fs::path(base_dir) / value.Scalar()).lexically_normal().string());
  }
}

std::string Pad(std::size_t i, std::size_t count) {
  std::string digits = std::to_string(i);
  std::size_t width = std::max<std::size_t>(4, std::to_string(count ? count - 1 : 0).size());
  return "m" + std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

SweepDef FromYaml(rio::YamlFile& file, const std::string& base_dir, const std::string& stem) {
  file.RefuseNullValues();
  SweepDef d;
  d.source = file.name();
  YamlNode root = file.Root();
  if (!root.IsMap()) {
    root.Error("a sweep is a map of keys (name, base, overrides, mode, axes, replicas, seeds)");
    file.ThrowIfErrors();
  }
  d.name = root.String("name", stem);

  // --- base scene ---
  const YamlNode base = root.Required("base");
  std::optional<lab::BiaxialDef> base_def;
  if (base.IsDefined()) {
    const std::string b = base.AsString();
    if (b == "default") {
      d.base = "default";
      base_def = ParseScene(DefaultSceneYaml(), "default scene");
    } else if (b.empty()) {
      if (base.IsScalar()) base.Error("expected 'default' or the path of a scene file");
    } else {
      const fs::path p = fs::path(b).is_relative() ? fs::path(base_dir) / b : fs::path(b);
      d.base = p.lexically_normal().string();
      if (!fs::is_regular_file(p)) {
        base.Error("cannot open the base scene '" + d.base + "' ('default' is the built-in)");
      } else {
        try {
          base_def = ReadScene(d.base);
        } catch (const rio::InputError& e) {
          // The base scene's own problems, under its own name and lines.
          for (const rio::Diagnostic& diag : e.diagnostics()) file.diagnostics().Add(diag);
        }
      }
    }
  }

  // --- overrides: {key.path: value} ---
  std::vector<Edit> override_edits;
  std::vector<YAML::Node> override_values;
  const YamlNode ov = root.Child("overrides");
  if (ov.IsDefined()) {
    if (!ov.IsMap()) {
      ov.Error("expected a map of scene key paths to values ({material.friction: 0.2}), got " +
               std::string(ov.IsSequence() ? "a list" : "'" + ov.raw().Scalar() + "'"));
    } else {
      std::set<std::string> seen;
      for (const auto& kv : ov.raw()) {
        Edit e;
        e.key = kv.first.Scalar();
        e.where = "overrides." + e.key;
        e.line = kv.first.Mark().line + 1;
        e.column = kv.first.Mark().column + 1;
        if (!seen.insert(e.key).second) {
          file.diagnostics().Add(
              d.source, e.line, e.column, "overrides", "duplicate key '" + e.key + "'");
          continue;
        }
        if (!ParsePath(e.key, &e.steps)) {
          file.diagnostics().Add(d.source,
                                 e.line,
                                 e.column,
                                 "overrides",
                                 "'" + e.key +
                                     "' is not a scene key path (like material.friction "
                                     "or loading.stages[1].dsigma)");
          continue;
        }
        d.overrides.emplace_back(e.key, ValueText(kv.second));
        override_edits.push_back(std::move(e));
        override_values.push_back(kv.second);
      }
    }
  }

  d.mode = root.Enum("mode", "grid", {"grid", "zip"}) == "zip" ? SweepMode::kZip : SweepMode::kGrid;

  // --- axes ---
  std::vector<Edit> axis_edits;
  std::vector<std::vector<YAML::Node>> axis_values;
  const YamlNode axes = root.Child("axes");
  std::set<std::string> axis_keys;
  for (const YamlNode& item : axes.Items()) {
    if (!item.IsMap()) {
      item.Error("an axis is a map {key: scene.key.path, values: [...]}");
      continue;
    }
    Edit e;
    const YamlNode key = item.Required("key");
    if (key.IsDefined()) e.key = key.AsString();
    e.where = item.path() + ".key";
    e.line = key.IsDefined() ? key.line() : item.line();
    e.column = key.IsDefined() ? key.column() : item.column();
    bool ok = !e.key.empty();
    if (key.IsDefined() && e.key.empty()) {
      key.Error("an empty key path; name a scene key (like material.friction)");
    }
    if (ok && !ParsePath(e.key, &e.steps)) {
      key.Error("'" + e.key +
                "' is not a scene key path (like material.friction or loading.stages[1].dsigma)");
      ok = false;
    }
    if (ok && !axis_keys.insert(e.key).second) {
      key.Error("'" + e.key + "' is an axis already");
      ok = false;
    }
    std::vector<YAML::Node> values;
    const YamlNode vals = item.Required("values");
    if (vals.IsDefined()) {
      if (!vals.IsSequence()) {
        vals.Error("expected a list of values [a, b, ...], got " +
                   std::string(vals.IsMap() ? "a map" : "'" + vals.raw().Scalar() + "'"));
        ok = false;
      } else if (vals.raw().size() == 0) {
        vals.Error("an axis needs at least one value");
        ok = false;
      } else {
        for (std::size_t i = 0; i < vals.raw().size(); ++i) values.push_back(vals.raw()[i]);
      }
    }
    item.Finish();
    if (!ok) continue;
    if (d.mode == SweepMode::kZip && !axis_values.empty() &&
        values.size() != axis_values.front().size()) {
      vals.Error("mode zip: every axis needs as many values as the first (" +
                 std::to_string(axis_values.front().size()) + "), got " +
                 std::to_string(values.size()));
      continue;
    }
    SweepAxis axis;
    axis.key = e.key;
    axis.line = e.line;
    for (const YAML::Node& v : values) axis.values.push_back(ValueText(v));
    d.axes.push_back(std::move(axis));
    axis_edits.push_back(std::move(e));
    axis_values.push_back(std::move(values));
  }

  // --- replicas by seed ---
  const bool has_replicas = root.Has("replicas");
  d.replicas = static_cast<int>(root.Int("replicas", 1, Range::Between(1, 1e6)));
  const YamlNode seeds = root.Child("seeds");
  if (seeds.IsDefined()) {
    if (has_replicas) seeds.Error("give either 'replicas' or 'seeds', not both");
    for (const YamlNode& s : seeds.Items()) {
      d.seeds.push_back(static_cast<std::uint64_t>(s.AsInt64(Range::Between(0, 4294967295.0))));
    }
    if (seeds.IsSequence() && d.seeds.empty()) seeds.Error("at least one seed is needed");
    if (!d.seeds.empty()) d.replicas = static_cast<int>(d.seeds.size());
  }
  if (axis_keys.count("seed") && (d.replicas > 1 || !d.seeds.empty())) {
    (seeds.IsDefined() ? seeds : root.Child("replicas"))
        .Error("'seed' is an axis: replicas by seed would overwrite it");
  }
  root.Finish();
  file.ThrowIfErrors();

  // --- the base tree: the base scene resolved (every key present), then the overrides ---
  YAML::Node tree0 = YAML::Load(ResolvedSceneYaml(*base_def));
  tree0.remove("program");
  std::set<std::string> reported;  // one diagnostic per edit and problem
  auto report = [&](const Edit& e, const std::string& message) {
    if (!reported.insert(e.where + "\n" + message).second) return;
    file.diagnostics().Add(d.source, e.line, e.column, e.where, message);
  };
  for (std::size_t i = 0; i < override_edits.size(); ++i) {
    YAML::Node v;
    MaybeAbsolute(override_edits[i].key, override_values[i], base_dir, &v);
    const std::string why = SetPath(tree0, override_edits[i].steps, v);
    if (!why.empty()) report(override_edits[i], why);
  }
  d.base_scene_yaml = Emit(tree0);
  std::uint64_t base_seed = base_def->seed;
  try {
    base_seed = std::stoull(tree0["seed"].Scalar());
  } catch (...) {
  }

  // --- members, first axis slowest, replica fastest ---
  std::vector<std::vector<std::size_t>> combos;
  if (axis_edits.empty()) {
    combos.emplace_back();
  } else if (d.mode == SweepMode::kZip) {
    for (std::size_t i = 0; i < axis_values.front().size(); ++i) {
      combos.emplace_back(axis_edits.size(), i);
    }
  } else {
    std::vector<std::size_t> c(axis_edits.size(), 0);
    while (true) {
      combos.push_back(c);
      std::size_t a = c.size();
      while (a > 0) {
        --a;
        if (++c[a] < axis_values[a].size()) break;
        c[a] = 0;
        if (a == 0) {
          a = c.size() + 1;  // wrapped around: done
          break;
        }
      }
      if (a == c.size() + 1) break;
    }
  }
  const bool seed_axis = axis_keys.count("seed") > 0;
  const std::size_t count = combos.size() * static_cast<std::size_t>(d.replicas);
  // (override, problem) -> the members that have it
  std::map<std::pair<std::size_t, std::string>, std::vector<std::size_t>> override_problems;
  for (const auto& combo : combos) {
    for (int r = 0; r < d.replicas; ++r) {
      SweepMember m;
      m.id = Pad(d.members.size(), count);
      m.replica = r;
      YAML::Node tree = YAML::Clone(tree0);
      for (std::size_t a = 0; a < axis_edits.size(); ++a) {
        const YAML::Node& raw = axis_values[a][combo[a]];
        m.values.push_back(d.axes[a].values[combo[a]]);
        YAML::Node v;
        MaybeAbsolute(axis_edits[a].key, raw, base_dir, &v);
        const std::string why = SetPath(tree, axis_edits[a].steps, v);
        if (!why.empty()) report(axis_edits[a], why);
      }
      if (!seed_axis) {
        m.seed = d.seeds.empty() ? base_seed + static_cast<std::uint64_t>(r)
                                 : d.seeds[static_cast<std::size_t>(r)];
        tree["seed"] = m.seed;
      } else {
        try {
          m.seed = std::stoull(tree["seed"].Scalar());
        } catch (...) {
        }
      }
      m.scene_yaml = Emit(tree);
      try {
        m.def = ParseScene(m.scene_yaml, d.source + " member " + m.id);
      } catch (const rio::InputError& err) {
        std::string why;
        for (const rio::Diagnostic& diag : err.diagnostics()) {
          const std::string where = diag.where == "(top level)" ? "" : diag.where;
          // A key the scene does not know: the axis or override that wrote it is at fault.
          if (diag.message.rfind("unknown key '", 0) == 0) {
            const std::size_t q = diag.message.find('\'', 13);
            const std::string key = diag.message.substr(13, q - 13);
            const std::string full = where.empty() ? key : where + "." + key;
            bool found = false;
            for (const auto* edits : {&axis_edits, &override_edits}) {
              for (const Edit& e : *edits) {
                if (IsPrefixPath(full, e.key)) {
                  report(e,
                         "'" + e.key + "' is not a scene key (docs/scenes.md): " +
                             (where.empty() ? "" : where + ": ") + diag.message);
                  found = true;
                }
              }
            }
            if (found) continue;
          }
          // A problem with a key an override wrote (and no axis touches) is the override's
          // when every member has it: see below.
          const std::string text = (where.empty() ? "" : where + ": ") + diag.message;
          const bool by_axis =
              std::any_of(axis_edits.begin(), axis_edits.end(), [&](const Edit& e) {
                return IsPrefixPath(where, e.key) || IsPrefixPath(e.key, where);
              });
          bool by_override = false;
          for (std::size_t o = 0; o < override_edits.size() && !by_axis; ++o) {
            const Edit& e = override_edits[o];
            if (IsPrefixPath(e.key, where) || IsPrefixPath(where, e.key)) {
              override_problems[{o, text}].push_back(d.members.size());
              by_override = true;
            }
          }
          if (!by_override) why += (why.empty() ? "" : "; ") + text;
        }
        m.error = why;
      }
      d.members.push_back(std::move(m));
    }
  }
  // An override's value that the scene refuses in every member is a problem of the sweep file;
  // otherwise (it depends on an axis value) it fails only the members that have it.
  for (const auto& [problem, members] : override_problems) {
    if (members.size() == d.members.size()) {
      report(override_edits[problem.first], problem.second);
      continue;
    }
    for (std::size_t i : members) {
      std::string& why = d.members[i].error;
      why += (why.empty() ? "" : "; ") + problem.second;
    }
  }
  for (SweepMember& m : d.members) {
    if (!m.def && m.error.empty()) m.error = "the scene was refused";
  }
  file.ThrowIfErrors();
  return d;
}

}  // namespace

std::string_view ToString(SweepMode mode) { return mode == SweepMode::kZip ? "zip" : "grid"; }

SweepDef ParseSweep(const std::string& text, const std::string& name, const std::string& base_dir) {
  rio::YamlFile file = rio::YamlFile::FromString(text, name);
  return FromYaml(file, base_dir, fs::path(name).stem().string());
}

SweepDef ReadSweep(const std::string& path) {
  rio::YamlFile file = rio::YamlFile::Load(path);
  const std::string dir = fs::path(path).parent_path().string();
  return FromYaml(file, dir.empty() ? "." : dir, fs::path(path).stem().string());
}

std::string ResolvedSweepYaml(const SweepDef& d) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << d.name;
  e << YAML::Key << "source" << YAML::Value << d.source;
  e << YAML::Key << "base" << YAML::Value << d.base;
  if (!d.overrides.empty()) {
    e << YAML::Key << "overrides" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : d.overrides) e << YAML::Key << k << YAML::Value << YAML::Load(v);
    e << YAML::EndMap;
  }
  e << YAML::Key << "mode" << YAML::Value << std::string(ToString(d.mode));
  e << YAML::Key << "axes" << YAML::Value << YAML::BeginSeq;
  for (const SweepAxis& a : d.axes) {
    e << YAML::BeginMap << YAML::Key << "key" << YAML::Value << a.key;
    e << YAML::Key << "values" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& v : a.values) e << YAML::Load(v);
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "replicas" << YAML::Value << d.replicas;
  if (!d.seeds.empty()) {
    e << YAML::Key << "seeds" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (std::uint64_t s : d.seeds) e << s;
    e << YAML::EndSeq;
  }
  e << YAML::Key << "base_scene" << YAML::Value << YAML::Load(d.base_scene_yaml);
  e << YAML::Key << "members" << YAML::Value << YAML::BeginSeq;
  for (const SweepMember& m : d.members) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "id" << YAML::Value << m.id;
    for (std::size_t a = 0; a < d.axes.size(); ++a) {
      e << YAML::Key << d.axes[a].key << YAML::Value << YAML::Load(m.values[a]);
    }
    e << YAML::Key << "replica" << YAML::Value << m.replica;
    e << YAML::Key << "seed" << YAML::Value << m.seed;
    if (!m.def) e << YAML::Key << "refused" << YAML::Value << m.error;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  // The same provenance block as scene.resolved.yaml's.
  e << YAML::Key << "program" << YAML::Value << YAML::Flow
    << YAML::Load("{name: ratchet, version: '" + std::string(Version()) + "'}");
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace app
