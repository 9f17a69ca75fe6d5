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

// Reads one sweep file into a SweepDef: the sweep's own keys first (every problem with them is
// reported together), then the members, each the base tree with its axis values read back by
// ParseScene. A member's scene problem is attributed to the axis or override that wrote the key.
class SweepReader {
 public:
  SweepReader(rio::YamlFile& file, const std::string& base_dir)
      : file_(file), base_dir_(base_dir) {}

  SweepDef Read(const std::string& stem) {
    file_.RefuseNullValues();
    d_.source = file_.name();
    YamlNode root = file_.Root();
    if (!root.IsMap()) {
      root.Error("a sweep is a map of keys (name, base, overrides, mode, axes, replicas, seeds)");
      file_.ThrowIfErrors();
    }
    d_.name = root.String("name", stem);
    const std::optional<biaxial::BiaxialDef> base_def = ReadBase(root.Required("base"));
    ReadOverrides(root.Child("overrides"));
    d_.mode =
        root.Enum("mode", "grid", {"grid", "zip"}) == "zip" ? SweepMode::kZip : SweepMode::kGrid;
    const YamlNode axes = root.Child("axes");
    for (const YamlNode& item : axes.Items()) ReadAxis(item);
    ReadReplicas(root);
    root.Finish();
    file_.ThrowIfErrors();

    // The base tree: the base scene resolved (every key present), then the overrides.
    YAML::Node tree0 = YAML::Load(ResolvedSceneYaml(*base_def));
    tree0.remove("program");
    for (std::size_t i = 0; i < override_edits_.size(); ++i) {
      YAML::Node v;
      MaybeAbsolute(override_edits_[i].key, override_values_[i], base_dir_, &v);
      const std::string why = SetPath(tree0, override_edits_[i].steps, v);
      if (!why.empty()) Report(override_edits_[i], why);
    }
    d_.base_scene_yaml = Emit(tree0);
    std::uint64_t base_seed = base_def->seed;
    try {
      base_seed = std::stoull(tree0["seed"].Scalar());
    } catch (...) {
    }

    // Members, first axis slowest, replica fastest.
    const std::vector<std::vector<std::size_t>> combos = Combinations();
    const std::size_t count = combos.size() * static_cast<std::size_t>(d_.replicas);
    for (const auto& combo : combos) {
      for (int r = 0; r < d_.replicas; ++r) AddMember(tree0, combo, r, base_seed, count);
    }
    SettleOverrideProblems();
    for (SweepMember& m : d_.members) {
      if (!m.def && m.error.empty()) m.error = "the scene was refused";
    }
    file_.ThrowIfErrors();
    return d_;
  }

 private:
  // `base:`: "default" or the path of a scene file (relative to the sweep file's directory).
  // Empty when it could not be read (the problem is reported).
  std::optional<biaxial::BiaxialDef> ReadBase(const YamlNode& base) {
    if (!base.IsDefined()) return std::nullopt;
    const std::string b = base.AsString();
    if (b == "default") {
      d_.base = "default";
      return ParseScene(DefaultSceneYaml(), "default scene");
    }
    if (b.empty()) {
      if (base.IsScalar()) base.Error("expected 'default' or the path of a scene file");
      return std::nullopt;
    }
    const fs::path p = fs::path(b).is_relative() ? fs::path(base_dir_) / b : fs::path(b);
    d_.base = p.lexically_normal().string();
    if (!fs::is_regular_file(p)) {
      base.Error("cannot open the base scene '" + d_.base + "' ('default' is the built-in)");
      return std::nullopt;
    }
    try {
      return ReadScene(d_.base);
    } catch (const rio::InputError& e) {
      // The base scene's own problems, under its own name and lines.
      for (const rio::Diagnostic& diag : e.diagnostics()) file_.diagnostics().Add(diag);
    }
    return std::nullopt;
  }

  // `overrides: {key.path: value}`.
  void ReadOverrides(const YamlNode& ov) {
    if (!ov.IsDefined()) return;
    if (!ov.IsMap()) {
      ov.Error("expected a map of scene key paths to values ({material.friction: 0.2}), got " +
               std::string(ov.IsSequence() ? "a list" : "'" + ov.raw().Scalar() + "'"));
      return;
    }
    std::set<std::string> seen;
    for (const auto& kv : ov.raw()) {
      Edit e;
      e.key = kv.first.Scalar();
      e.where = "overrides." + e.key;
      e.line = kv.first.Mark().line + 1;
      e.column = kv.first.Mark().column + 1;
      if (!seen.insert(e.key).second) {
        file_.diagnostics().Add(d_.source, e.line, e.column, "overrides",
                                "duplicate key '" + e.key + "'");
        continue;
      }
      if (!ParsePath(e.key, &e.steps)) {
        file_.diagnostics().Add(d_.source, e.line, e.column, "overrides",
                                "'" + e.key +
                                    "' is not a scene key path (like material.friction "
                                    "or loading.stages[1].dsigma)");
        continue;
      }
      d_.overrides.emplace_back(e.key, ValueText(kv.second));
      override_edits_.push_back(std::move(e));
      override_values_.push_back(kv.second);
    }
  }

  // The key path of an axis {key, values}, checked; false when it is not usable.
  bool ReadAxisKey(const YamlNode& item, Edit* e) {
    const YamlNode key = item.Required("key");
    if (key.IsDefined()) e->key = key.AsString();
    e->where = item.path() + ".key";
    e->line = key.IsDefined() ? key.line() : item.line();
    e->column = key.IsDefined() ? key.column() : item.column();
    bool ok = !e->key.empty();
    if (key.IsDefined() && e->key.empty()) {
      key.Error("an empty key path; name a scene key (like material.friction)");
    }
    if (ok && !ParsePath(e->key, &e->steps)) {
      key.Error("'" + e->key +
                "' is not a scene key path (like material.friction or loading.stages[1].dsigma)");
      ok = false;
    }
    if (ok && !axis_keys_.insert(e->key).second) {
      key.Error("'" + e->key + "' is an axis already");
      ok = false;
    }
    return ok;
  }

  // The values of an axis, checked; false when they are not usable.
  static bool ReadAxisValues(const YamlNode& vals, std::vector<YAML::Node>* values) {
    if (!vals.IsDefined()) return true;
    if (!vals.IsSequence()) {
      vals.Error("expected a list of values [a, b, ...], got " +
                 std::string(vals.IsMap() ? "a map" : "'" + vals.raw().Scalar() + "'"));
      return false;
    }
    if (vals.raw().size() == 0) {
      vals.Error("an axis needs at least one value");
      return false;
    }
    for (std::size_t i = 0; i < vals.raw().size(); ++i) values->push_back(vals.raw()[i]);
    return true;
  }

  // One item of `axes:`.
  void ReadAxis(const YamlNode& item) {
    if (!item.IsMap()) {
      item.Error("an axis is a map {key: scene.key.path, values: [...]}");
      return;
    }
    Edit e;
    bool ok = ReadAxisKey(item, &e);
    std::vector<YAML::Node> values;
    const YamlNode vals = item.Required("values");
    ok = ReadAxisValues(vals, &values) && ok;
    item.Finish();
    if (!ok) return;
    if (d_.mode == SweepMode::kZip && !axis_values_.empty() &&
        values.size() != axis_values_.front().size()) {
      vals.Error("mode zip: every axis needs as many values as the first (" +
                 std::to_string(axis_values_.front().size()) + "), got " +
                 std::to_string(values.size()));
      return;
    }
    SweepAxis axis;
    axis.key = e.key;
    axis.line = e.line;
    for (const YAML::Node& v : values) axis.values.push_back(ValueText(v));
    d_.axes.push_back(std::move(axis));
    axis_edits_.push_back(std::move(e));
    axis_values_.push_back(std::move(values));
  }

  // Replicas by seed: `replicas: K` or `seeds: [...]`.
  void ReadReplicas(const YamlNode& root) {
    const bool has_replicas = root.Has("replicas");
    d_.replicas = static_cast<int>(root.Int("replicas", 1, Range::Between(1, 1e6)));
    const YamlNode seeds = root.Child("seeds");
    if (seeds.IsDefined()) {
      if (has_replicas) seeds.Error("give either 'replicas' or 'seeds', not both");
      for (const YamlNode& s : seeds.Items()) {
        d_.seeds.push_back(static_cast<std::uint64_t>(s.AsInt64(Range::Between(0, 4294967295.0))));
      }
      if (seeds.IsSequence() && d_.seeds.empty()) seeds.Error("at least one seed is needed");
      if (!d_.seeds.empty()) d_.replicas = static_cast<int>(d_.seeds.size());
    }
    if (axis_keys_.count("seed") && (d_.replicas > 1 || !d_.seeds.empty())) {
      (seeds.IsDefined() ? seeds : root.Child("replicas"))
          .Error("'seed' is an axis: replicas by seed would overwrite it");
    }
  }

  // The value index of every axis for each combination: the grid (first axis slowest) or the
  // zipped axes; one empty combination without axes.
  std::vector<std::vector<std::size_t>> Combinations() const {
    std::vector<std::vector<std::size_t>> combos;
    if (axis_edits_.empty()) {
      combos.emplace_back();
    } else if (d_.mode == SweepMode::kZip) {
      for (std::size_t i = 0; i < axis_values_.front().size(); ++i) {
        combos.emplace_back(axis_edits_.size(), i);
      }
    } else {
      std::vector<std::size_t> c(axis_edits_.size(), 0);
      while (true) {
        combos.push_back(c);
        std::size_t a = c.size();
        while (a > 0) {
          --a;
          if (++c[a] < axis_values_[a].size()) break;
          c[a] = 0;
          if (a == 0) {
            a = c.size() + 1;  // wrapped around: done
            break;
          }
        }
        if (a == c.size() + 1) break;
      }
    }
    return combos;
  }

  // Member `replica` of one combination: the base tree with the axis values and the seed.
  void AddMember(const YAML::Node& tree0, const std::vector<std::size_t>& combo, int replica,
                 std::uint64_t base_seed, std::size_t count) {
    SweepMember m;
    m.id = Pad(d_.members.size(), count);
    m.replica = replica;
    YAML::Node tree = YAML::Clone(tree0);
    for (std::size_t a = 0; a < axis_edits_.size(); ++a) {
      const YAML::Node& raw = axis_values_[a][combo[a]];
      m.values.push_back(d_.axes[a].values[combo[a]]);
      YAML::Node v;
      MaybeAbsolute(axis_edits_[a].key, raw, base_dir_, &v);
      const std::string why = SetPath(tree, axis_edits_[a].steps, v);
      if (!why.empty()) Report(axis_edits_[a], why);
    }
    if (axis_keys_.count("seed") == 0) {
      m.seed = d_.seeds.empty() ? base_seed + static_cast<std::uint64_t>(replica)
                                : d_.seeds[static_cast<std::size_t>(replica)];
      tree["seed"] = m.seed;
    } else {
      try {
        m.seed = std::stoull(tree["seed"].Scalar());
      } catch (...) {
      }
    }
    m.scene_yaml = Emit(tree);
    try {
      m.def = ParseScene(m.scene_yaml, d_.source + " member " + m.id);
    } catch (const rio::InputError& err) {
      std::string why;
      for (const rio::Diagnostic& diag : err.diagnostics()) {
        const std::string text = Attribute(diag);
        if (!text.empty()) why += (why.empty() ? "" : "; ") + text;
      }
      m.error = why;
    }
    d_.members.push_back(std::move(m));
  }

  // One problem of the member being added with its scene: an unknown key is the fault of the
  // axis or override that wrote it (reported against the sweep file); a problem with a key an
  // override wrote (and no axis touches) is the override's when every member has it (kept for
  // SettleOverrideProblems). Returns the text the member's error keeps, or "".
  std::string Attribute(const rio::Diagnostic& diag) {
    const std::string where = diag.where == "(top level)" ? "" : diag.where;
    if (diag.message.rfind("unknown key '", 0) == 0) {
      const std::size_t q = diag.message.find('\'', 13);
      const std::string key = diag.message.substr(13, q - 13);
      const std::string full = where.empty() ? key : where + "." + key;
      bool found = false;
      for (const auto* edits : {&axis_edits_, &override_edits_}) {
        for (const Edit& e : *edits) {
          if (IsPrefixPath(full, e.key)) {
            Report(e, "'" + e.key + "' is not a scene key (docs/scenes.md): " +
                          (where.empty() ? "" : where + ": ") + diag.message);
            found = true;
          }
        }
      }
      if (found) return "";
    }
    const std::string text = (where.empty() ? "" : where + ": ") + diag.message;
    const bool by_axis = std::any_of(axis_edits_.begin(), axis_edits_.end(), [&](const Edit& e) {
      return IsPrefixPath(where, e.key) || IsPrefixPath(e.key, where);
    });
    bool by_override = false;
    for (std::size_t o = 0; o < override_edits_.size() && !by_axis; ++o) {
      const Edit& e = override_edits_[o];
      if (IsPrefixPath(e.key, where) || IsPrefixPath(where, e.key)) {
        override_problems_[{o, text}].push_back(d_.members.size());
        by_override = true;
      }
    }
    return by_override ? "" : text;
  }

  // An override's value that the scene refuses in every member is a problem of the sweep file;
  // otherwise (it depends on an axis value) it fails only the members that have it.
  void SettleOverrideProblems() {
    for (const auto& [problem, members] : override_problems_) {
      if (members.size() == d_.members.size()) {
        Report(override_edits_[problem.first], problem.second);
        continue;
      }
      for (std::size_t i : members) {
        std::string& why = d_.members[i].error;
        why += (why.empty() ? "" : "; ") + problem.second;
      }
    }
  }

  // One diagnostic per edit and problem.
  void Report(const Edit& e, const std::string& message) {
    if (!reported_.insert(e.where + "\n" + message).second) return;
    file_.diagnostics().Add(d_.source, e.line, e.column, e.where, message);
  }

  rio::YamlFile& file_;
  const std::string base_dir_;
  SweepDef d_;
  std::vector<Edit> override_edits_;
  std::vector<YAML::Node> override_values_;
  std::vector<Edit> axis_edits_;
  std::vector<std::vector<YAML::Node>> axis_values_;
  std::set<std::string> axis_keys_;
  std::set<std::string> reported_;
  // (override, problem) -> the members that have it
  std::map<std::pair<std::size_t, std::string>, std::vector<std::size_t>> override_problems_;
};

}  // namespace

std::string_view ToString(SweepMode mode) { return mode == SweepMode::kZip ? "zip" : "grid"; }

SweepDef ParseSweep(const std::string& text, const std::string& name, const std::string& base_dir) {
  rio::YamlFile file = rio::YamlFile::FromString(text, name);
  return SweepReader(file, base_dir).Read(fs::path(name).stem().string());
}

SweepDef ReadSweep(const std::string& path) {
  rio::YamlFile file = rio::YamlFile::Load(path);
  const std::string dir = fs::path(path).parent_path().string();
  return SweepReader(file, dir.empty() ? "." : dir).Read(fs::path(path).stem().string());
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
