#include "evolution/toml_reader.hpp"

#include <cstdint>
#include <string>

namespace springbok {

namespace {

// counts in a config are small: anything larger is a typing mistake
std::int64_t count_at(const TableReader& t, const toml::node& n, const std::string& path) {
  const std::int64_t x = t.as_integer(n, path);
  if (x < 0 || x > 1000000) t.errors().fail(t.position_of(n), path, "out of range: " + std::to_string(x));
  return x;
}

}  // namespace

std::array<int, 3> int3(const TableReader& t, std::string_view key, const std::array<int, 3>& fallback) {
  const toml::node* n = t.find(key);
  if (!n) return fallback;
  const std::string path = t.path_of(key);
  const toml::array& arr = t.as_array(*n, path, 3, "integers [nx, ny, nz]");
  std::array<int, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) v[i] = static_cast<int>(count_at(t, arr[i], index_path(path, i)));
  return v;
}

std::pair<int, int> int_pair(const TableReader& t, std::string_view key, std::pair<int, int> fallback) {
  const toml::node* n = t.find(key);
  if (!n) return fallback;
  const std::string path = t.path_of(key);
  const toml::array& arr = t.as_array(*n, path, 2, "integers [min, max]");
  const std::int64_t lo = count_at(t, arr[0], index_path(path, 0));
  const std::int64_t hi = count_at(t, arr[1], index_path(path, 1));
  return {static_cast<int>(lo), static_cast<int>(hi)};
}

Range range(const TableReader& t, std::string_view key, const Range& fallback) {
  const toml::node* n = t.find(key);
  if (!n) return fallback;
  const std::string path = t.path_of(key);
  const toml::array& arr = t.as_array(*n, path, 2, "numbers [lo, hi]");
  return {t.as_number(arr[0], index_path(path, 0)), t.as_number(arr[1], index_path(path, 1))};
}

Range range_or_value(const TableReader& t, std::string_view key, const Range& fallback) {
  const toml::node* n = t.find(key);
  if (!n) return fallback;
  if (n->is_array()) return range(t, key, fallback);
  if (!n->is_number())
    t.fail(key, "expected a number (fixed) or an array [lo, hi] (evolved), got " + type_name(*n));
  const double v = t.as_number(*n, t.path_of(key));
  return {v, v};
}

}  // namespace springbok
