// Tables of an enum's names: written once, read both ways (a config's text
// to the value, the value to its name in files and logs).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace springbok {

template <class Enum>
using NameTable = std::pair<std::string_view, Enum>;

// `value`'s name in `table`; "?" for a value the table lacks.
template <class Enum, std::size_t N>
constexpr std::string_view name_in(const NameTable<Enum> (&table)[N], Enum value) {
  for (const auto& [name, v] : table)
    if (v == value) return name;
  return "?";
}

// "a, b, c": every name of `table`, for a message or a help text.
template <class Enum, std::size_t N>
std::string names_in(const NameTable<Enum> (&table)[N]) {
  std::string names;
  for (const auto& entry : table) names += (names.empty() ? "" : ", ") + std::string(entry.first);
  return names;
}

// The value named `name` in `table`; nullopt for a name it lacks.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> value_in(const NameTable<Enum> (&table)[N], std::string_view name) {
  for (const auto& [n, v] : table)
    if (n == name) return v;
  return std::nullopt;
}

}  // namespace springbok
