#include "python/scene_arrays.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/spring_attributes.hpp"
#include "python/arrays.hpp"

namespace springbok::python {

const char* const kFromArraysDoc = R"(A scene of numpy arrays, checked as its scene file would be (messages name
the scene keys, as "<arrays>:LINE:COL: spring[3].k: must be > 0").
  positions  (n, 3) initial positions [m]
  masses     (n,) [kg], or one number for every mass
  springs    (m, 2) integer mass indices of each spring's ends
Per spring, each an (m,) array or one value for all (the [[spring]] keys):
  k [N/m], rest [m] (default: the ends' distance), b (breathing amplitude,
  relative), c (breathing phase [rad]), cable (tension only), dashpot [N s/m]
Per mass: velocities (n, 3) [m/s], fixed (n,) bool (anchored),
  locked (n, 3) bool (velocity held at 0 along x, y, z).
ground: True, or a dict of [ground] keys (stiffness, mu_s, mu_k, normal);
  absent or False: no ground.
Every other keyword is a [simulation] key: dt (a number or "auto"), duration,
  integrator, gravity, damping, damping_per_second, drag, omega,
  breathing_ramp, dt_fraction, allow_unstable_dt. dt and duration are required.)";

namespace {

constexpr const char* kSource = "<arrays>";

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;  // shortest text that reads back as v
  std::string text(buffer, end);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";  // a TOML float, not an integer
  return text;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", ch);
      out += escape;
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

// A keyword's value as TOML: a bool, a number, a string or a list of them.
std::string toml_value(py::handle value, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return std::to_string(value.cast<long long>());
  if (py::isinstance<py::float_>(value)) return number_text(value.cast<double>());
  if (py::isinstance<py::str>(value)) return quoted(value.cast<std::string>());
  if (py::isinstance<py::sequence>(value) || py::hasattr(value, "__array__")) {
    std::string out = "[";
    for (py::handle item : py::iter(value)) out += (out.size() > 1 ? ", " : "") + toml_value(item, key);
    return out + "]";
  }
  if (py::hasattr(value, "__float__")) return number_text(value.cast<double>());  // numpy scalars
  throw std::invalid_argument(key + ": expected a number, a string, a bool or a list, got a " +
                              std::string(py::str(value.get_type().attr("__name__"))));
}

std::string vec3_text(const double* v) {
  return "[" + number_text(v[0]) + ", " + number_text(v[1]) + ", " + number_text(v[2]) + "]";
}

// One value per item of `name`: an array of `count`, or one value broadcast.
DoubleArray per_item(py::handle value, const std::string& name, py::ssize_t count) {
  if (!py::isinstance<py::sequence>(value) && !py::hasattr(value, "__array__"))
    return double_array(py::module_::import("numpy").attr("full")(count, value), name, {count});
  return double_array(value, name, {count});
}

BoolArray per_item_bool(py::handle value, const std::string& name, py::ssize_t count) {
  if (py::isinstance<py::bool_>(value)) return bool_array(py::module_::import("numpy").attr("full")(count, value), name, {count});
  return bool_array(value, name, {count});
}

void write_masses(std::string& toml, const DoubleArray& positions, const DoubleArray& masses, py::dict& settings) {
  const py::ssize_t n = positions.shape(0);
  const auto velocities = settings.contains("velocities")
                              ? std::optional(double_array(settings.attr("pop")("velocities"), "velocities", {n, 3}))
                              : std::nullopt;
  const auto fixed = settings.contains("fixed") ? std::optional(per_item_bool(settings.attr("pop")("fixed"), "fixed", n))
                                                : std::nullopt;
  const auto locked = settings.contains("locked")
                          ? std::optional(bool_array(settings.attr("pop")("locked"), "locked", {n, 3}))
                          : std::nullopt;
  for (py::ssize_t i = 0; i < n; ++i) {
    toml += "\n[[mass]]\nposition = " + vec3_text(positions.data() + 3 * i) + "\nmass = " + number_text(masses.data()[i]) + "\n";
    if (velocities) toml += "velocity = " + vec3_text(velocities->data() + 3 * i) + "\n";
    if (fixed && fixed->data()[i]) toml += "fixed = true\n";
    if (locked) {
      std::string axes;
      for (int a = 0; a < 3; ++a)
        if (locked->data()[3 * i + a]) axes += std::string(axes.empty() ? "" : ", ") + "\"" + "xyz"[a] + "\"";
      if (!axes.empty()) toml += "locked = [" + axes + "]\n";
    }
  }
}

// the [[spring]] keys given, each with its values
struct SpringColumn {
  std::string key;
  DoubleArray values;
  bool is_bool = false;
};

std::vector<SpringColumn> spring_columns(py::dict& settings, py::ssize_t count) {
  std::vector<SpringColumn> columns;
  const auto take = [&](const char* key, bool is_bool, bool required, const char* what) {
    if (!settings.contains(key)) {
      if (required && count > 0)
        throw std::invalid_argument(std::string(key) + ": required (" + what + "): an array of one per spring, or one value for all");
      return;
    }
    const py::object value = settings.attr("pop")(key);
    columns.push_back({key, is_bool ? DoubleArray::ensure(per_item_bool(value, key, count)) : per_item(value, key, count), is_bool});
  };
#define SPRINGBOK_SPRING_KEYWORD(type, member, key, fallback, bound, material, need, what) \
  take(key, std::is_same_v<type, bool>, std::string_view(#need) == "required", what);
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_SPRING_KEYWORD)
#undef SPRINGBOK_SPRING_KEYWORD
  return columns;
}

void write_springs(std::string& toml, const IndexArray& ends, const std::vector<SpringColumn>& columns) {
  for (py::ssize_t s = 0; s < ends.shape(0); ++s) {
    toml += "\n[[spring]]\nends = [" + std::to_string(ends.data()[2 * s]) + ", " + std::to_string(ends.data()[2 * s + 1]) + "]\n";
    for (const SpringColumn& c : columns) {
      const double v = c.values.data()[s];
      toml += c.key + " = " + (c.is_bool ? (v != 0.0 ? "true" : "false") : number_text(v)) + "\n";
    }
  }
}

void write_table(std::string& toml, const char* name, const py::dict& keys) {
  toml += std::string("[") + name + "]\n";
  for (const auto& [key, value] : keys) {
    const std::string k = py::str(key);
    toml += k + " = " + toml_value(value, k) + "\n";
  }
}

void write_ground(std::string& toml, py::dict& settings) {
  if (!settings.contains("ground")) return;
  const py::object ground = settings.attr("pop")("ground");
  if (py::isinstance<py::bool_>(ground)) {
    if (ground.cast<bool>()) toml += "\n[ground]\n";
    return;
  }
  if (!py::isinstance<py::dict>(ground))
    throw std::invalid_argument("ground: expected True, False or a dict of [ground] keys (stiffness, mu_s, mu_k, normal)");
  toml += "\n";
  write_table(toml, "ground", ground.cast<py::dict>());
}

}  // namespace

Scene scene_from_arrays(py::handle positions_in, py::handle masses_in, py::handle springs_in, const py::kwargs& kwargs) {
  const DoubleArray positions = double_array(positions_in, "positions", {kAny, 3});
  const py::ssize_t n = positions.shape(0);
  const DoubleArray masses = per_item(masses_in, "masses", n);
  const IndexArray ends = index_array(springs_in, "springs", {kAny, 2});
  py::dict settings(kwargs);  // a copy: keys are taken out as they are written
  std::string toml;
  std::string masses_text, springs_text, ground_text;
  write_masses(masses_text, positions, masses, settings);
  write_springs(springs_text, ends, spring_columns(settings, ends.shape(0)));
  write_ground(ground_text, settings);
  write_table(toml, "simulation", settings);  // the rest: [simulation] keys, unknown ones refused by the parser
  toml += ground_text + masses_text + springs_text;
  return parse_scene(toml, kSource);
}

}  // namespace springbok::python
