#include "app/formats/export/card_tree.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/io/csv.h"
#include "app/io/quoted.h"

namespace exporter {

CardNode CardNode::Number(double x) {
  if (std::isnan(x)) return Null();
  CardNode n;
  n.kind = Kind::kNumber;
  n.number = x;
  return n;
}

namespace {

std::string Scalar(const CardNode& n) {
  switch (n.kind) {
    case CardNode::Kind::kNull: return "null";
    case CardNode::Kind::kString: return rio::DoubleQuoted(n.text);
    case CardNode::Kind::kNumber:
      // inf is not JSON; the material reader refuses non-finite numbers, so this cannot occur
      // for a valid material, but keep the output parseable.
      return std::isfinite(n.number) ? rio::FormatDouble(n.number) : "null";
    case CardNode::Kind::kInteger: return std::to_string(n.integer);
    default: return "";
  }
}

bool IsScalar(const CardNode& n) {
  return n.kind != CardNode::Kind::kList && n.kind != CardNode::Kind::kMap;
}

bool AllScalars(const CardNode& n) {
  for (const CardNode& i : n.items) {
    if (!IsScalar(i)) return false;
  }
  for (const auto& [k, v] : n.entries) {
    if (!IsScalar(v)) return false;
  }
  return true;
}

// Flow style for small all-scalar maps and lists: {value: 1, stderr: 0.1}, [1, 2].
std::string Flow(const CardNode& n) {
  std::string s;
  if (n.kind == CardNode::Kind::kList) {
    s = "[";
    for (std::size_t i = 0; i < n.items.size(); ++i) s += (i ? ", " : "") + Scalar(n.items[i]);
    return s + "]";
  }
  s = "{";
  for (std::size_t i = 0; i < n.entries.size(); ++i) {
    s += (i ? ", " : "") + n.entries[i].first + ": " + Scalar(n.entries[i].second);
  }
  return s + "}";
}

void Yaml(const CardNode& n, int indent, std::ostringstream& o);

void YamlValue(const CardNode& v, int indent, std::ostringstream& o) {
  if (IsScalar(v)) {
    o << ' ' << Scalar(v) << '\n';
  } else if (AllScalars(v) && (v.items.size() + v.entries.size()) <= 6) {
    o << ' ' << Flow(v) << '\n';
  } else if (v.items.empty() && v.entries.empty()) {
    o << (v.kind == CardNode::Kind::kList ? " []\n" : " {}\n");
  } else {
    o << '\n';
    Yaml(v, indent + 2, o);
  }
}

void Yaml(const CardNode& n, int indent, std::ostringstream& o) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (n.kind == CardNode::Kind::kMap) {
    for (const auto& [k, v] : n.entries) {
      o << pad << k << ':';
      YamlValue(v, indent, o);
    }
  } else if (n.kind == CardNode::Kind::kList) {
    for (const CardNode& item : n.items) {
      if (item.kind == CardNode::Kind::kMap && !item.entries.empty()) {
        // "- key: value" then the other keys aligned under the first
        std::ostringstream inner;
        Yaml(item, indent + 2, inner);
        std::string text = inner.str();
        text.replace(0, static_cast<std::size_t>(indent + 2), pad + "- ");
        o << text;
      } else {
        o << pad << '-';
        YamlValue(item, indent, o);
      }
    }
  }
}

void Json(const CardNode& n, int indent, std::ostringstream& o) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  if (IsScalar(n)) {
    o << Scalar(n);
  } else if (n.kind == CardNode::Kind::kList) {
    if (n.items.empty()) {
      o << "[]";
      return;
    }
    o << "[\n";
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      o << pad;
      Json(n.items[i], indent + 2, o);
      o << (i + 1 < n.items.size() ? ",\n" : "\n");
    }
    o << std::string(static_cast<std::size_t>(indent), ' ') << ']';
  } else {
    if (n.entries.empty()) {
      o << "{}";
      return;
    }
    o << "{\n";
    for (std::size_t i = 0; i < n.entries.size(); ++i) {
      o << pad << rio::DoubleQuoted(n.entries[i].first) << ": ";
      Json(n.entries[i].second, indent + 2, o);
      o << (i + 1 < n.entries.size() ? ",\n" : "\n");
    }
    o << std::string(static_cast<std::size_t>(indent), ' ') << '}';
  }
}

}  // namespace

std::string RenderYaml(const CardNode& root, const std::string& header_comment) {
  std::ostringstream o;
  std::istringstream lines(header_comment);
  for (std::string line; std::getline(lines, line);) o << "# " << line << '\n';
  Yaml(root, 0, o);
  return o.str();
}

std::string RenderJson(const CardNode& root) {
  std::ostringstream o;
  Json(root, 0, o);
  o << '\n';
  return o.str();
}

}  // namespace exporter
