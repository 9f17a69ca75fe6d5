// dem/enum_names.h
// One string table per enum: an array of {value, name} pairs declared next to the enum, and the
// three look-ups that every reader, writer and message uses, so that a name is spelt once.
//
//   inline constexpr std::array<EnumName<IntegratorType>, 2> kIntegratorTypeNames{{
//       {IntegratorType::kGear5, "gear5"}, {IntegratorType::kVelocityVerlet, "verlet"}}};
//   NameOf(kIntegratorTypeNames, IntegratorType::kGear5)  -> "gear5"
//   ValueOf(kIntegratorTypeNames, "verlet")               -> IntegratorType::kVelocityVerlet
//   NamesOf(kIntegratorTypeNames)                         -> {"gear5", "verlet"}  (table order)
//
// The names are part of the file formats (scene YAML, study tables): change one only together
// with README.md.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dem {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

// The name of `value`, or "?" for a value the table does not hold.
template <typename E, std::size_t N>
constexpr std::string_view NameOf(const std::array<EnumName<E>, N>& table, E value) {
  for (const EnumName<E>& e : table) {
    if (e.value == value) return e.name;
  }
  return "?";
}

// The value called `name` (exact, case-sensitive), or nullopt.
template <typename E, std::size_t N>
constexpr std::optional<E> ValueOf(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const EnumName<E>& e : table) {
    if (e.name == name) return e.value;
  }
  return std::nullopt;
}

// Every name, in table order: the allowed values a reader lists in its error message.
template <typename E, std::size_t N>
std::vector<std::string> NamesOf(const std::array<EnumName<E>, N>& table) {
  std::vector<std::string> names;
  names.reserve(N);
  for (const EnumName<E>& e : table) names.emplace_back(e.name);
  return names;
}

}  // namespace dem
