#include "evolution/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace springbok {

namespace {

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string comma_list(std::initializer_list<std::string_view> names) {
  std::string out;
  for (const auto name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace

void ConfigErrors::fail(Position at, std::string_view key, std::string_view problem) const {
  std::string message = source_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": ";
  if (!key.empty()) {
    message += key;
    message += ": ";
  }
  message += problem;
  throw ConfigError(message);
}

Position position_of(const toml::node& n, Position fallback) {
  return n.source().begin.line > 0 ? n.source().begin : fallback;
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

TableReader::TableReader(const ConfigErrors& err, const toml::table* table, std::string path, Position at,
                         std::initializer_list<std::string_view> keys)
    : err_(err), table_(table), path_(std::move(path)), at_(table ? position_of(*table, at) : at) {
  if (!table_) return;
  for (const auto& [key, value] : *table_) {
    if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
    const Position where = key.source().begin.line > 0 ? key.source().begin : position_of(value, at_);
    err_.fail(where, path_of(key.str()), "unknown key (valid keys: " + comma_list(keys) + ")");
  }
}

std::string TableReader::path_of(std::string_view key) const {
  std::string p = path_;
  if (!p.empty()) p += '.';
  p += key;
  return p;
}

void TableReader::forbid(std::string_view key, std::string_view why) const {
  if (const toml::node* n = find(key)) err_.fail(at(*n), path_of(key), why);
}

void TableReader::fail(std::string_view key, std::string_view problem) const {
  const toml::node* n = find(key);
  err_.fail(n ? at(*n) : at_, path_of(key), problem);
}

double TableReader::as_number(const toml::node& n, const std::string& path) const {
  double v = 0.0;
  if (const auto* f = n.as_floating_point())
    v = f->get();
  else if (const auto* i = n.as_integer())
    v = static_cast<double>(i->get());
  else
    err_.fail(at(n), path, "expected a number, got " + type_name(n));
  if (!std::isfinite(v)) err_.fail(at(n), path, "must be a finite number, got " + format_number(v));
  return v;
}

std::int64_t TableReader::as_integer(const toml::node& n, const std::string& path) const {
  if (const auto* i = n.as_integer()) return i->get();
  std::string problem = "expected an integer, got " + type_name(n);
  if (n.is_floating_point()) problem += " (write it without a decimal point or exponent)";
  err_.fail(at(n), path, problem);
}

const toml::array& TableReader::as_array(const toml::node& n, const std::string& path, std::size_t length,
                                         std::string_view what) const {
  const auto* arr = n.as_array();
  const std::string expected = "expected an array of " + std::to_string(length) + " " + std::string(what);
  if (!arr) err_.fail(at(n), path, expected + ", got " + type_name(n));
  if (arr->size() != length)
    err_.fail(at(n), path, expected + ", got " + std::to_string(arr->size()) + " element" +
                               (arr->size() == 1 ? "" : "s"));
  return *arr;
}

double TableReader::number(std::string_view key, double fallback) const {
  const toml::node* n = find(key);
  return n ? as_number(*n, path_of(key)) : fallback;
}

std::int64_t TableReader::integer(std::string_view key, std::int64_t fallback) const {
  const toml::node* n = find(key);
  return n ? as_integer(*n, path_of(key)) : fallback;
}

int TableReader::small_integer(std::string_view key, int fallback) const {
  const std::int64_t v = integer(key, fallback);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail(key, "too large: " + std::to_string(v));
  return static_cast<int>(v);
}

bool TableReader::boolean(std::string_view key, bool fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (const auto* b = n->as_boolean()) return b->get();
  err_.fail(at(*n), path_of(key), "expected a boolean (true or false), got " + type_name(*n));
}

std::optional<std::string> TableReader::string(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  if (const auto* s = n->as_string()) return s->get();
  err_.fail(at(*n), path_of(key), "expected a string, got " + type_name(*n));
}

Vec3 TableReader::vec3(std::string_view key, const Vec3& fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const std::string path = path_of(key);
  const toml::array& arr = as_array(*n, path, 3, "numbers [x, y, z]");
  Vec3 v{};
  for (std::size_t i = 0; i < 3; ++i) v[i] = as_number(arr[i], path + "[" + std::to_string(i) + "]");
  return v;
}

std::array<int, 3> TableReader::int3(std::string_view key, const std::array<int, 3>& fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const std::string path = path_of(key);
  const toml::array& arr = as_array(*n, path, 3, "integers [nx, ny, nz]");
  std::array<int, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::int64_t x = as_integer(arr[i], path + "[" + std::to_string(i) + "]");
    if (x < 0 || x > 1000000) err_.fail(at(arr[i]), path + "[" + std::to_string(i) + "]", "out of range: " + std::to_string(x));
    v[i] = static_cast<int>(x);
  }
  return v;
}

std::pair<int, int> TableReader::int_pair(std::string_view key, std::pair<int, int> fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const std::string path = path_of(key);
  const toml::array& arr = as_array(*n, path, 2, "integers [min, max]");
  std::int64_t v[2];
  for (std::size_t i = 0; i < 2; ++i) {
    v[i] = as_integer(arr[i], path + "[" + std::to_string(i) + "]");
    if (v[i] < 0 || v[i] > 1000000) err_.fail(at(arr[i]), path + "[" + std::to_string(i) + "]", "out of range: " + std::to_string(v[i]));
  }
  return {static_cast<int>(v[0]), static_cast<int>(v[1])};
}

Range TableReader::range(std::string_view key, const Range& fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const std::string path = path_of(key);
  const toml::array& arr = as_array(*n, path, 2, "numbers [lo, hi]");
  return {as_number(arr[0], path + "[0]"), as_number(arr[1], path + "[1]")};
}

Range TableReader::range_or_value(std::string_view key, const Range& fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (n->is_array()) return range(key, fallback);
  if (!n->is_number())
    err_.fail(at(*n), path_of(key), "expected a number (fixed) or an array [lo, hi] (evolved), got " + type_name(*n));
  const double v = as_number(*n, path_of(key));
  return {v, v};
}

}  // namespace springbok
