// A small ordered document tree rendered as YAML (block style) or JSON, for the material card.
// Numbers are printed with rio::FormatDouble (shortest text that reads back bit-identical);
// NaN is written as null (JSON has no NaN).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace exporter {

struct CardNode {
  enum class Kind { kNull, kString, kNumber, kInteger, kList, kMap };
  Kind kind = Kind::kNull;
  std::string text;    // kString
  double number = 0;   // kNumber
  long integer = 0;    // kInteger
  std::vector<CardNode> items;                          // kList
  std::vector<std::pair<std::string, CardNode>> entries;  // kMap, in order

  static CardNode Null() { return {}; }
  static CardNode String(std::string s) {
    CardNode n;
    n.kind = Kind::kString;
    n.text = std::move(s);
    return n;
  }
  static CardNode Number(double x);  // NaN -> Null
  static CardNode Integer(long i) {
    CardNode n;
    n.kind = Kind::kInteger;
    n.integer = i;
    return n;
  }
  static CardNode List() {
    CardNode n;
    n.kind = Kind::kList;
    return n;
  }
  static CardNode Map() {
    CardNode n;
    n.kind = Kind::kMap;
    return n;
  }
  CardNode& Add(std::string key, CardNode value) {
    entries.emplace_back(std::move(key), std::move(value));
    return entries.back().second;
  }
  CardNode& Push(CardNode value) {
    items.push_back(std::move(value));
    return items.back();
  }
};

std::string RenderYaml(const CardNode& root, const std::string& header_comment);
std::string RenderJson(const CardNode& root);

}  // namespace exporter
