// Sweep files: a base scene plus axes over scene keys, combined as a grid or zipped, with
// replicas by seed (docs/sweeps.md). Every member is the base scene's YAML tree with the axis
// values written at their key paths, read back by ParseScene, so a member gets the same strict
// validation as a scene file. Problems with the sweep file itself (unknown keys, wrong types, an
// axis path that is not a scene key) are errors naming the sweep file, line and key, all
// reported together (rio::InputError). A value that a member's scene refuses (out of range, or
// failing the physics checks) fails that member only: it is recorded in SweepMember::error and
// the sweep runs the others.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/biaxial/definition.h"

namespace app {

enum class SweepMode { kGrid, kZip };

struct SweepAxis {
  std::string key;                  // scene key path, e.g. "loading.stages[1].dsigma"
  std::vector<std::string> values;  // each value as YAML text (a scalar as written)
  int line = 0;                     // 1-based line of the axis in the sweep file
};

struct SweepMember {
  std::string id;                   // "m0003": position in definition order, zero-padded
  std::vector<std::string> values;  // one per axis, as SweepAxis::values
  int replica = 0;
  std::uint64_t seed = 0;
  std::string scene_yaml;              // the member's scene (base + overrides + axis values)
  std::optional<biaxial::BiaxialDef> def;  // empty when the scene was refused
  std::string error;                   // why it was refused (one line), when def is empty
};

struct SweepDef {
  std::string name;             // label; the sweep file's stem by default
  std::string source;           // the sweep file's path ("" for text)
  std::string base;             // "default" or the base scene's path as resolved
  std::string base_scene_yaml;  // the base scene resolved, with the overrides applied
  std::vector<std::pair<std::string, std::string>> overrides;  // key path, YAML text
  SweepMode mode = SweepMode::kGrid;
  std::vector<SweepAxis> axes;
  int replicas = 1;
  std::vector<std::uint64_t> seeds;  // explicit seeds of the replicas, if given
  std::vector<SweepMember> members;  // in definition order (first axis slowest, replica fastest)
};

// Reads a sweep file; a relative `base:` path is resolved against the sweep file's directory.
SweepDef ReadSweep(const std::string& path);
// The same from text, reported under `name`; a relative base path is resolved against base_dir.
SweepDef ParseSweep(const std::string& text,
                    const std::string& name,
                    const std::string& base_dir = ".");

// sweep.resolved.yaml: the definition with the base scene resolved and the member list.
std::string ResolvedSweepYaml(const SweepDef& def);

std::string_view ToString(SweepMode mode);

}  // namespace app
