// A text value as a double-quoted scalar that is valid both as a JSON string and as a YAML
// double-quoted scalar, so that no value is re-typed on reading ("no", "1e3", "P0: x").
#pragma once

#include <string>

namespace rio {

std::string DoubleQuoted(const std::string& s);

}  // namespace rio
