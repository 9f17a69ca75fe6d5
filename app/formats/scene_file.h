// Scene files: YAML <-> biaxial::BiaxialDef. Every key, its units, default and valid range are in
// docs/scenes.md. Unknown keys, wrong types and out-of-range values are errors naming the file,
// line and key path, all reported together (rio::InputError); then BiaxialDef::Validate()'s
// physics checks are reported the same way.
#pragma once

#include <string>

#include "dem/biaxial/definition.h"

namespace app {

// Reads and validates a scene file. A relative sample.file is resolved against the scene's
// directory.
biaxial::BiaxialDef ReadScene(const std::string& path);
// The same from text (for the built-in default scene and tests), reported under `name`.
biaxial::BiaxialDef ParseScene(const std::string& text, const std::string& name);

// The scene with every default filled in, as YAML that ParseScene reads back to the same
// BiaxialDef, plus `program: {name: ratchet, version: ...}` (scene.resolved.yaml, docs/design.md §8).
std::string ResolvedSceneYaml(const biaxial::BiaxialDef& def);

// A scene argument of the command line: the word `default` for the built-in scene (reported
// as "default scene"), else a scene file (ReadScene).
biaxial::BiaxialDef ReadSceneOrDefault(const std::string& path_or_default);

// The built-in default scene (data/scenes/default.yaml carries the same text).
const char* DefaultSceneYaml();

}  // namespace app
