// Tables of an enum's names: written once, read both ways (a config's text
// to the value, the value to its name in files and logs).
#pragma once

#include <cstddef>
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

}  // namespace springbok
