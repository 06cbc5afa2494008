#include "core/strict_toml.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace springbok {

namespace {

std::string comma_list(std::span<const std::string_view> names) {
  std::string out;
  for (const auto name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace

void Errors::fail(Position at, std::string_view key, std::string_view problem) const {
  std::string message = source_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": ";
  if (!key.empty()) {
    message += key;
    message += ": ";
  }
  message += problem;
  std::rethrow_exception(error(message));
}

Position position_or(const toml::source_region& region, Position fallback) {
  return region.begin.line > 0 ? region.begin : fallback;
}

Position position_or(const toml::node& n, Position fallback) { return position_or(n.source(), fallback); }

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

std::string index_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

toml::table parse_toml(const Errors& err, std::string_view text, std::string_view source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    err.fail(position_or(e.source(), kStartOfFile), "syntax error", e.description());
  }
}

// ---------------------------------------------------------------- TableReader

TableReader::TableReader(const Errors& err, const toml::table* table, std::string path, Position at,
                         std::span<const std::string_view> keys)
    : err_(err), table_(table), path_(std::move(path)), at_(table ? position_or(*table, at) : at) {
  if (!table_) return;
  for (const auto& [key, value] : *table_) {
    if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
    err_.fail(position_or(key.source(), position_of(value)), path_of(key.str()),
              "unknown key (valid keys: " + comma_list(keys) + ")");
  }
}

std::string TableReader::path_of(std::string_view key) const {
  std::string p = path_;
  if (!p.empty()) p += '.';
  p += key;
  return p;
}

void TableReader::fail(std::string_view key, std::string_view problem) const {
  const toml::node* n = find(key);
  err_.fail(n ? position_of(*n) : at_, path_of(key), problem);
}

void TableReader::forbid(std::string_view key, std::string_view why) const {
  if (has(key)) fail(key, why);
}

const toml::node& TableReader::required(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) err_.fail(at_, path_of(key), "missing required key");
  return *n;
}

// a TOML integer is accepted where a float is expected, never the other way round
double TableReader::as_number(const toml::node& n, const std::string& path) const {
  double v = 0.0;
  if (const auto* f = n.as_floating_point())
    v = f->get();
  else if (const auto* i = n.as_integer())
    v = static_cast<double>(i->get());
  else
    err_.fail(position_of(n), path, "expected a number, got " + type_name(n));
  if (!std::isfinite(v)) err_.fail(position_of(n), path, "must be a finite number, got " + format_number(v));
  return v;
}

std::int64_t TableReader::as_integer(const toml::node& n, const std::string& path) const {
  if (const auto* i = n.as_integer()) return i->get();
  std::string problem = "expected an integer, got " + type_name(n);
  if (n.is_floating_point()) problem += " (write it without a decimal point or exponent)";
  err_.fail(position_of(n), path, problem);
}

const toml::array& TableReader::as_array(const toml::node& n, const std::string& path, std::size_t length,
                                         std::string_view what) const {
  const auto* arr = n.as_array();
  const std::string expected = "expected an array of " + std::to_string(length) + " " + std::string(what);
  if (!arr) err_.fail(position_of(n), path, expected + ", got " + type_name(n));
  if (arr->size() != length)
    err_.fail(position_of(n), path, expected + ", got " + std::to_string(arr->size()) + " element" +
                                        (arr->size() == 1 ? "" : "s"));
  return *arr;
}

std::optional<double> TableReader::optional_number(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  return as_number(*n, path_of(key));
}

double TableReader::number(std::string_view key, double fallback) const {
  return optional_number(key).value_or(fallback);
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
  fail(key, "expected a boolean (true or false), got " + type_name(*n));
}

std::optional<std::string> TableReader::string(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  if (const auto* s = n->as_string()) return s->get();
  fail(key, "expected a string, got " + type_name(*n));
}

Vec3 TableReader::vec3(std::string_view key, const Vec3& fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const std::string path = path_of(key);
  const toml::array& arr = as_array(*n, path, 3, "numbers [x, y, z]");
  Vec3 v{};
  for (std::size_t i = 0; i < 3; ++i) v[i] = as_number(arr[i], index_path(path, i));
  return v;
}

Vec3 TableReader::required_vec3(std::string_view key) const {
  required(key);
  return vec3(key, {});
}

// ---------------------------------------------------------------- tables of the root

const toml::table* single_table(const Errors& err, const toml::table& root, std::string_view name) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (const auto* t = n->as_table()) return t;
  err.fail(position_or(*n, kStartOfFile), name,
           "expected a table [" + std::string(name) + "], got " + type_name(*n));
}

TableReader top_level_table(const Errors& err, const toml::table& root, std::string_view name,
                            std::initializer_list<std::string_view> keys) {
  return TableReader(err, single_table(err, root, name), std::string(name), kStartOfFile, keys);
}

std::vector<std::pair<const toml::table*, Position>> table_array(const Errors& err, const toml::table& root,
                                                                 std::string_view name) {
  std::vector<std::pair<const toml::table*, Position>> entries;
  const toml::node* n = root.get(name);
  if (!n) return entries;
  const Position array_at = position_or(*n, kStartOfFile);
  const auto* arr = n->as_array();
  if (!arr)
    err.fail(array_at, name, "expected an array of tables [[" + std::string(name) + "]], got " + type_name(*n));
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& entry = (*arr)[i];
    const Position at = position_or(entry, array_at);
    const auto* t = entry.as_table();
    if (!t) err.fail(at, index_path(name, i), "expected a table, got " + type_name(entry));
    entries.emplace_back(t, at);
  }
  return entries;
}

}  // namespace springbok
