// The value kinds of run configs that scene files do not have, read from a
// strict TOML table (core/strict_toml.hpp): grid sizes, counts and gene ranges.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "body/gene_operators.hpp"
#include "core/strict_toml.hpp"

namespace springbok {

// [nx, ny, nz] and [min, max], each in [0, 1000000]
std::array<int, 3> int3(const TableReader& t, std::string_view key, const std::array<int, 3>& fallback);
std::pair<int, int> int_pair(const TableReader& t, std::string_view key, std::pair<int, int> fallback);
// [lo, hi]
Range range(const TableReader& t, std::string_view key, const Range& fallback);
// [lo, hi] (evolved) or v (fixed: [v, v])
Range range_or_value(const TableReader& t, std::string_view key, const Range& fallback);

}  // namespace springbok
