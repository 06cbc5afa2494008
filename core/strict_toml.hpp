// Strict, typed reading of TOML tables, shared by scene files and run configs:
// unknown keys are rejected, integers are not taken for floats nor floats for
// integers, and every problem stops the parse with "source:line:column: key:
// problem", pointing at the offending value, or at its table when it is absent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <initializer_list>
#include <optional>
#include <string>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "core/model_spec.hpp"

namespace springbok {

using Position = toml::source_position;

// where a message points when nothing better is known (a missing table, an empty file)
constexpr Position kStartOfFile{1, 1};

// Formats "source:line:column: key: problem" and throws it as the error type
// of the file being read (ErrorsAs<SceneError>, ErrorsAs<ConfigError>).
class Errors {
 public:
  explicit Errors(std::string_view source) : source_(source) {}
  virtual ~Errors() = default;

  [[noreturn]] void fail(Position at, std::string_view key, std::string_view problem) const;
  const std::string& source() const { return source_; }

 private:
  // returned rather than thrown, so that fail() is visibly [[noreturn]]
  virtual std::exception_ptr error(const std::string& message) const = 0;

  std::string source_;
};

template <class Error>
class ErrorsAs final : public Errors {
 public:
  using Errors::Errors;

 private:
  std::exception_ptr error(const std::string& message) const override {
    return std::make_exception_ptr(Error(message));
  }
};

// implicitly created nodes (the parent of [a.b], say) carry no position
Position position_or(const toml::source_region& region, Position fallback);
Position position_or(const toml::node& n, Position fallback);

std::string type_name(const toml::node& n);                            // "an integer", "a table", ...
std::string index_path(std::string_view parent, std::size_t index);    // "mass[2]"
std::string format_number(double v);                                  // as std::ostream writes it

toml::table parse_toml(const Errors& err, std::string_view text, std::string_view source);

// One table; keys outside `keys` are rejected on construction. A null table
// is an absent one: every key takes its fallback.
class TableReader {
 public:
  TableReader(const Errors& err, const toml::table* table, std::string path, Position at,
              std::span<const std::string_view> keys);
  TableReader(const Errors& err, const toml::table* table, std::string path, Position at,
              std::initializer_list<std::string_view> keys)
      : TableReader(err, table, std::move(path), at, std::span<const std::string_view>(keys.begin(), keys.size())) {}

  bool present() const { return table_ != nullptr; }
  bool has(std::string_view key) const { return find(key) != nullptr; }
  const toml::node* find(std::string_view key) const { return table_ ? table_->get(key) : nullptr; }
  const Errors& errors() const { return err_; }
  const std::string& path() const { return path_; }
  Position position() const { return at_; }
  std::string path_of(std::string_view key) const;
  Position position_of(const toml::node& value) const { return position_or(value, at_); }

  // at the key's value, or at the table when the key is absent
  [[noreturn]] void fail(std::string_view key, std::string_view problem) const;
  // fails when the key is present: it does not apply here (`why` says why)
  void forbid(std::string_view key, std::string_view why) const;
  const toml::node& required(std::string_view key) const;

  std::optional<double> optional_number(std::string_view key) const;
  double number(std::string_view key, double fallback) const;
  std::int64_t integer(std::string_view key, std::int64_t fallback) const;
  int small_integer(std::string_view key, int fallback) const;   // fits an int
  bool boolean(std::string_view key, bool fallback) const;
  std::optional<std::string> string(std::string_view key) const;
  Vec3 vec3(std::string_view key, const Vec3& fallback) const;
  Vec3 required_vec3(std::string_view key) const;

  // a string naming one of a fixed set of options; `what` names them in the message
  template <class Enum>
  Enum choice(std::string_view key, Enum fallback, std::string_view what,
              std::initializer_list<std::pair<std::string_view, Enum>> options) const {
    return choice(key, fallback, what, std::span<const std::pair<std::string_view, Enum>>(options.begin(), options.size()));
  }

  template <class Enum>
  Enum choice(std::string_view key, Enum fallback, std::string_view what,
              std::span<const std::pair<std::string_view, Enum>> options) const {
    const auto text = string(key);
    if (!text) return fallback;
    std::string valid;
    for (const auto& [name, value] : options) {
      if (name == *text) return value;
      valid += valid.empty() ? "" : ", ";
      valid += name;
    }
    fail(key, "unknown " + std::string(what) + " \"" + *text + "\" (valid: " + valid + ")");
  }

  // A value inside this table (an array element, say) at `path`, for readers
  // of kinds this class does not know.
  double as_number(const toml::node& n, const std::string& path) const;
  std::int64_t as_integer(const toml::node& n, const std::string& path) const;
  const toml::array& as_array(const toml::node& n, const std::string& path, std::size_t length,
                              std::string_view what) const;

 private:
  const Errors& err_;
  const toml::table* table_;
  std::string path_;
  Position at_;
};

// The table [name] of root; nullptr when absent.
const toml::table* single_table(const Errors& err, const toml::table& root, std::string_view name);

// A reader of [name], absent or not.
TableReader top_level_table(const Errors& err, const toml::table& root, std::string_view name,
                            std::initializer_list<std::string_view> keys);

// The entries of [[name]] with their positions; empty when absent.
std::vector<std::pair<const toml::table*, Position>> table_array(const Errors& err, const toml::table& root,
                                                                 std::string_view name);

}  // namespace springbok
