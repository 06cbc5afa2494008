// Strict, typed reading of TOML tables for run configs: unknown keys are
// rejected, and every problem is reported as "source:line:column: key: problem",
// as scene files do (core/scene.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

#include "core/model_spec.hpp"
#include "evolution/config_file.hpp"
#include "evolution/gene_operators.hpp"

namespace springbok {

using Position = toml::source_position;

constexpr Position kStartOfFile{1, 1};

// Throws ConfigError "source:line:col: key: problem".
class ConfigErrors {
 public:
  explicit ConfigErrors(std::string_view source) : source_(source) {}
  [[noreturn]] void fail(Position at, std::string_view key, std::string_view problem) const;
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// implicitly created nodes carry no position
Position position_of(const toml::node& n, Position fallback);

std::string type_name(const toml::node& n);

// One table; rejects keys outside `keys` on construction. Absent keys give the
// fallback. A TOML integer is accepted where a float is expected, never the
// other way round.
class TableReader {
 public:
  TableReader(const ConfigErrors& err, const toml::table* table, std::string path, Position at,
              std::initializer_list<std::string_view> keys);

  bool present() const { return table_ != nullptr; }
  bool has(std::string_view key) const { return find(key) != nullptr; }
  const std::string& path() const { return path_; }
  Position position() const { return at_; }
  std::string path_of(std::string_view key) const;

  // fails when the key is present: it does not apply here (`why` says why)
  void forbid(std::string_view key, std::string_view why) const;
  [[noreturn]] void fail(std::string_view key, std::string_view problem) const;

  double number(std::string_view key, double fallback) const;
  std::int64_t integer(std::string_view key, std::int64_t fallback) const;
  int small_integer(std::string_view key, int fallback) const;   // fits an int
  bool boolean(std::string_view key, bool fallback) const;
  std::optional<std::string> string(std::string_view key) const;
  Vec3 vec3(std::string_view key, const Vec3& fallback) const;
  std::array<int, 3> int3(std::string_view key, const std::array<int, 3>& fallback) const;
  std::pair<int, int> int_pair(std::string_view key, std::pair<int, int> fallback) const;
  Range range(std::string_view key, const Range& fallback) const;            // [lo, hi]
  Range range_or_value(std::string_view key, const Range& fallback) const;   // [lo, hi] or v (fixed)

  template <class Enum>
  Enum choice(std::string_view key, Enum fallback,
              std::initializer_list<std::pair<std::string_view, Enum>> options) const {
    const auto text = string(key);
    if (!text) return fallback;
    std::string valid;
    for (const auto& [name, value] : options) {
      if (name == *text) return value;
      valid += valid.empty() ? "" : ", ";
      valid += name;
    }
    fail(key, "unknown value \"" + *text + "\" (valid: " + valid + ")");
  }

 private:
  const toml::node* find(std::string_view key) const { return table_ ? table_->get(key) : nullptr; }
  Position at(const toml::node& n) const { return position_of(n, at_); }
  double as_number(const toml::node& n, const std::string& path) const;
  std::int64_t as_integer(const toml::node& n, const std::string& path) const;
  const toml::array& as_array(const toml::node& n, const std::string& path, std::size_t length,
                              std::string_view what) const;

  const ConfigErrors& err_;
  const toml::table* table_;
  std::string path_;
  Position at_;
};

}  // namespace springbok
