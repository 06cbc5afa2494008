#include "core/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <toml++/toml.h>

#include "core/primitives.hpp"

namespace springbok {

namespace {

using Position = toml::source_position;

// where the message points when nothing better is known (a missing table, an empty scene)
constexpr Position kStartOfFile{1, 1};

// ---------------------------------------------------------------- messages

// Throws SceneError "source:line:col: key: problem".
class Errors {
 public:
  explicit Errors(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(Position at, std::string_view key, std::string_view problem) const {
    std::string message = source_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": ";
    if (!key.empty()) {
      message += key;
      message += ": ";
    }
    message += problem;
    throw SceneError(message);
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// implicitly created nodes (the parent of [a.b], say) carry no position
Position region_start(const toml::source_region& region, Position fallback) {
  return region.begin.line > 0 ? region.begin : fallback;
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

std::string join_path(std::string_view parent, std::string_view key) {
  std::string path(parent);
  if (!path.empty()) path += '.';
  path += key;
  return path;
}

std::string index_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

std::string comma_list(std::initializer_list<std::string_view> names) {
  std::string out;
  for (const auto name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string format_vec3(const Vec3& v) {
  return "(" + format_number(v[0]) + ", " + format_number(v[1]) + ", " + format_number(v[2]) + ")";
}

// ---------------------------------------------------------------- values

// a TOML integer is accepted where a float is expected, never the other way round
double read_number(const Errors& err, const toml::node& n, const std::string& path, Position at) {
  double v = 0.0;
  if (const auto* f = n.as_floating_point())
    v = f->get();
  else if (const auto* i = n.as_integer())
    v = static_cast<double>(i->get());
  else
    err.fail(at, path, "expected a number, got " + type_name(n));
  if (!std::isfinite(v)) err.fail(at, path, "must be a finite number, got " + format_number(v));
  return v;
}

std::int64_t read_integer(const Errors& err, const toml::node& n, const std::string& path, Position at) {
  if (const auto* i = n.as_integer()) return i->get();
  std::string problem = "expected an integer, got " + type_name(n);
  if (n.is_floating_point()) problem += " (write it without a decimal point or exponent)";
  err.fail(at, path, problem);
}

const toml::array& read_array(const Errors& err, const toml::node& n, const std::string& path,
                              Position at, std::size_t length, std::string_view what) {
  const auto* arr = n.as_array();
  const std::string expected = "expected an array of " + std::to_string(length) + " " + std::string(what);
  if (!arr) err.fail(at, path, expected + ", got " + type_name(n));
  if (arr->size() != length)
    err.fail(at, path, expected + ", got " + std::to_string(arr->size()) + " element" +
                           (arr->size() == 1 ? "" : "s"));
  return *arr;
}

Vec3 read_vec3(const Errors& err, const toml::node& n, const std::string& path, Position at) {
  const toml::array& arr = read_array(err, n, path, at, 3, "numbers [x, y, z]");
  Vec3 v{};
  for (std::size_t i = 0; i < 3; ++i)
    v[i] = read_number(err, arr[i], index_path(path, i), region_start(arr[i].source(), at));
  return v;
}

// constraints on a number, checked where it is read so the message points at it
enum class Bound { any, positive, non_negative, fraction, amplitude };

void check_bound(const Errors& err, double v, Bound bound, const std::string& path, Position at) {
  const std::string got = ", got " + format_number(v);
  switch (bound) {
    case Bound::any: return;
    case Bound::positive:
      if (!(v > 0.0)) err.fail(at, path, "must be > 0" + got);
      return;
    case Bound::non_negative:
      if (!(v >= 0.0)) err.fail(at, path, "must be >= 0" + got);
      return;
    case Bound::fraction:
      if (!(v > 0.0 && v <= 1.0)) err.fail(at, path, "must be in (0, 1]" + got);
      return;
    case Bound::amplitude:
      if (!(std::abs(v) < 1.0)) err.fail(at, path, "must satisfy |b| < 1" + got);
      return;
  }
}

// ---------------------------------------------------------------- tables

// One TOML table: rejects unknown keys up front, then reads typed values with
// defaults. Positions fall back to the table's own when a value has none.
class TableReader {
 public:
  TableReader(const Errors& err, const toml::table& table, std::string path, Position at,
              std::initializer_list<std::string_view> keys)
      : err_(err), table_(table), path_(std::move(path)), at_(at) {
    for (const auto& [key, value] : table_) {
      if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
      err_.fail(region_start(key.source(), region_start(value.source(), at_)), path_of(key.str()),
                "unknown key (valid keys: " + comma_list(keys) + ")");
    }
  }

  const Errors& errors() const { return err_; }
  const std::string& path() const { return path_; }
  Position position() const { return at_; }
  const toml::node* find(std::string_view key) const { return table_.get(key); }
  std::string path_of(std::string_view key) const { return join_path(path_, key); }
  Position position_of(const toml::node& value) const { return region_start(value.source(), at_); }

  const toml::node& required(std::string_view key) const {
    const toml::node* n = find(key);
    if (!n) err_.fail(at_, path_of(key), "missing required key");
    return *n;
  }

  [[noreturn]] void fail(const toml::node& value, std::string_view key, std::string_view problem) const {
    err_.fail(position_of(value), path_of(key), problem);
  }

  std::optional<double> optional_number(std::string_view key, Bound bound) const {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    const double v = read_number(err_, *n, path_of(key), position_of(*n));
    check_bound(err_, v, bound, path_of(key), position_of(*n));
    return v;
  }

  double number(std::string_view key, double fallback, Bound bound = Bound::any) const {
    return optional_number(key, bound).value_or(fallback);
  }

  double required_number(std::string_view key, Bound bound) const {
    required(key);
    return *optional_number(key, bound);
  }

  Vec3 vec3(std::string_view key, const Vec3& fallback) const {
    const toml::node* n = find(key);
    return n ? read_vec3(err_, *n, path_of(key), position_of(*n)) : fallback;
  }

  Vec3 required_vec3(std::string_view key) const {
    const toml::node& n = required(key);
    return read_vec3(err_, n, path_of(key), position_of(n));
  }

  bool boolean(std::string_view key, bool fallback) const {
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (const auto* b = n->as_boolean()) return b->get();
    fail(*n, key, "expected a boolean (true or false), got " + type_name(*n));
  }

  std::optional<std::string> string(std::string_view key) const {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    if (const auto* s = n->as_string()) return s->get();
    fail(*n, key, "expected a string, got " + type_name(*n));
  }

  // a string naming one of a fixed set of options
  template <class Enum>
  Enum choice(std::string_view key, Enum fallback, std::string_view what,
              std::initializer_list<std::pair<std::string_view, Enum>> options) const {
    const auto text = string(key);
    if (!text) return fallback;
    std::string valid;
    for (const auto& [name, value] : options) {
      if (name == *text) return value;
      valid += valid.empty() ? "" : ", ";
      valid += name;
    }
    fail(*find(key), key, "unknown " + std::string(what) + " \"" + *text + "\" (valid: " + valid + ")");
  }

 private:
  const Errors& err_;
  const toml::table& table_;
  std::string path_;
  Position at_;
};

// A single [name] table; nullptr when absent.
const toml::table* single_table(const Errors& err, const toml::table& root, std::string_view name) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (const auto* t = n->as_table()) return t;
  err.fail(region_start(n->source(), kStartOfFile), name,
           "expected a table [" + std::string(name) + "], got " + type_name(*n));
}

// The entries of [[name]] with their positions; empty when absent.
std::vector<std::pair<const toml::table*, Position>> table_array(const Errors& err,
                                                                 const toml::table& root,
                                                                 std::string_view name) {
  std::vector<std::pair<const toml::table*, Position>> entries;
  const toml::node* n = root.get(name);
  if (!n) return entries;
  const Position array_at = region_start(n->source(), kStartOfFile);
  const auto* arr = n->as_array();
  if (!arr)
    err.fail(array_at, name, "expected an array of tables [[" + std::string(name) + "]], got " + type_name(*n));
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& entry = (*arr)[i];
    const Position at = region_start(entry.source(), array_at);
    const auto* t = entry.as_table();
    if (!t) err.fail(at, index_path(name, i), "expected a table, got " + type_name(entry));
    entries.emplace_back(t, at);
  }
  return entries;
}

constexpr std::array<std::string_view, 8> kTopLevelTables{
    "simulation", "ground", "meta", "mass", "spring", "cube", "lattice", "tetrahedron"};

void check_top_level(const Errors& err, const toml::table& root) {
  for (const auto& [key, value] : root) {
    const auto name = key.str();
    if (std::find(kTopLevelTables.begin(), kTopLevelTables.end(), name) != kTopLevelTables.end()) continue;
    const bool is_table = value.is_table() || value.is_array_of_tables();
    err.fail(region_start(key.source(), region_start(value.source(), kStartOfFile)), name,
             std::string(is_table ? "unknown table" : "unknown top-level key") +
                 " (valid tables: [simulation], [ground], [meta], [[mass]], [[spring]], [[cube]], "
                 "[[lattice]], [[tetrahedron]])");
  }
}

// ---------------------------------------------------------------- simulation, ground, meta

SimulationParams read_simulation(const Errors& err, const toml::table& root) {
  const toml::table* table = single_table(err, root, "simulation");
  if (!table) err.fail(kStartOfFile, "simulation", "missing required table [simulation] (it needs dt and duration)");
  const TableReader t(err, *table, "simulation", region_start(table->source(), kStartOfFile),
                      {"dt", "duration", "integrator", "gravity", "damping", "drag", "omega",
                       "breathing_ramp"});
  SimulationParams sim;
  sim.dt = t.required_number("dt", Bound::positive);
  sim.duration = t.required_number("duration", Bound::non_negative);
  sim.integrator = t.choice("integrator", sim.integrator, "integrator",
                            {{"explicit_euler", Integrator::explicit_euler},
                             {"symplectic_euler", Integrator::symplectic_euler},
                             {"verlet", Integrator::verlet},
                             {"rk4", Integrator::rk4}});
  sim.gravity = t.vec3("gravity", sim.gravity);
  sim.damping = t.number("damping", sim.damping, Bound::fraction);
  sim.drag = t.number("drag", sim.drag, Bound::non_negative);
  sim.omega = t.number("omega", sim.omega);
  sim.breathing_ramp = t.number("breathing_ramp", sim.breathing_ramp, Bound::non_negative);
  return sim;
}

// the table's presence is what turns the ground on
GroundParams read_ground(const Errors& err, const toml::table& root) {
  GroundParams ground;
  const toml::table* table = single_table(err, root, "ground");
  if (!table) return ground;
  const TableReader t(err, *table, "ground", region_start(table->source(), kStartOfFile),
                      {"stiffness", "mu_s", "mu_k", "normal"});
  ground.enabled = true;
  ground.stiffness = t.number("stiffness", ground.stiffness, Bound::positive);
  ground.mu_s = t.number("mu_s", ground.mu_s, Bound::non_negative);
  ground.mu_k = t.number("mu_k", ground.mu_k, Bound::non_negative);
  ground.normal = t.choice("normal", ground.normal, "friction normal",
                           {{"applied", FrictionNormal::applied}, {"reaction", FrictionNormal::reaction}});
  return ground;
}

// informational only: type-checked, then dropped
void check_meta(const Errors& err, const toml::table& root) {
  const toml::table* table = single_table(err, root, "meta");
  if (!table) return;
  const TableReader t(err, *table, "meta", region_start(table->source(), kStartOfFile),
                      {"name", "description"});
  t.string("name");
  t.string("description");
}

// ---------------------------------------------------------------- masses

std::array<bool, 3> read_locked(const TableReader& t) {
  std::array<bool, 3> locked{false, false, false};
  const toml::node* n = t.find("locked");
  if (!n) return locked;
  const auto* arr = n->as_array();
  if (!arr) t.fail(*n, "locked", "expected an array of axis names (\"x\", \"y\", \"z\"), got " + type_name(*n));
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& entry = (*arr)[i];
    const std::string path = index_path(t.path_of("locked"), i);
    const Position at = t.position_of(entry);
    const auto* name = entry.as_string();
    if (!name) t.errors().fail(at, path, "expected an axis name (\"x\", \"y\" or \"z\"), got " + type_name(entry));
    const std::string& axis = name->get();
    const auto found = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
    if (found < 0) t.errors().fail(at, path, "unknown axis \"" + axis + "\" (valid: x, y, z)");
    if (locked[found]) t.errors().fail(at, path, "axis \"" + axis + "\" is listed twice");
    locked[found] = true;
  }
  return locked;
}

void read_masses(const Errors& err, const toml::table& root, ModelSpec& spec) {
  const auto entries = table_array(err, root, "mass");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const TableReader t(err, *entries[i].first, index_path("mass", i), entries[i].second,
                        {"position", "mass", "velocity", "fixed", "locked"});
    MassSpec m;
    m.position = t.required_vec3("position");
    m.mass = t.required_number("mass", Bound::positive);
    m.velocity = t.vec3("velocity", m.velocity);
    m.fixed = t.boolean("fixed", m.fixed);
    m.locked_axes = read_locked(t);
    spec.masses.push_back(m);
  }
}

// ---------------------------------------------------------------- primitives

using PrimitiveParams = std::variant<CubeParams, LatticeParams, TetrahedronParams>;

struct Primitive {
  Position at;
  std::string path;          // e.g. "lattice[1]", for messages
  PrimitiveParams params;
  std::size_t node_count = 0;
};

SpringMaterial read_material(const TableReader& t) {
  SpringMaterial material;
  material.k = t.number("k", material.k, Bound::positive);
  material.amplitude = t.number("b", material.amplitude, Bound::amplitude);
  material.phase = t.number("c", material.phase);
  return material;
}

CubeParams read_cube(const TableReader& t) {
  CubeParams p;
  p.center = t.required_vec3("center");
  p.size = t.number("size", p.size, Bound::positive);
  p.mass = t.number("mass", p.mass, Bound::positive);
  p.velocity = t.vec3("velocity", p.velocity);
  p.material = read_material(t);
  return p;
}

TetrahedronParams read_tetrahedron(const TableReader& t) {
  TetrahedronParams p;
  p.center = t.required_vec3("center");
  p.size = t.number("size", p.size, Bound::positive);
  p.mass = t.number("mass", p.mass, Bound::positive);
  p.velocity = t.vec3("velocity", p.velocity);
  p.material = read_material(t);
  return p;
}

// node indices are 32-bit, so a lattice must stay below that many nodes
constexpr std::size_t kMaxMasses = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());

std::array<int, 3> read_cells(const TableReader& t) {
  const toml::node& n = t.required("cells");
  const std::string path = t.path_of("cells");
  const toml::array& arr = read_array(t.errors(), n, path, t.position_of(n), 3, "integers [nx, ny, nz]");
  std::array<int, 3> cells{};
  double nodes = 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string entry_path = index_path(path, i);
    const Position at = t.position_of(arr[i]);
    const std::int64_t count = read_integer(t.errors(), arr[i], entry_path, at);
    if (count < 1) t.errors().fail(at, entry_path, "must be >= 1, got " + std::to_string(count));
    if (count >= static_cast<std::int64_t>(kMaxMasses))
      t.errors().fail(at, entry_path, "too large: " + std::to_string(count));
    cells[i] = static_cast<int>(count);
    nodes *= static_cast<double>(count + 1);
  }
  if (nodes > static_cast<double>(kMaxMasses))
    t.errors().fail(t.position_of(n), path, "too many nodes (" + format_number(nodes) + ")");
  return cells;
}

LatticeParams read_lattice(const TableReader& t) {
  LatticeParams p;
  p.center = t.required_vec3("center");
  p.cells = read_cells(t);
  p.cell_size = t.number("cell_size", p.cell_size, Bound::positive);
  p.mass_per_node = t.number("mass_per_node", p.mass_per_node, Bound::positive);
  p.velocity = t.vec3("velocity", p.velocity);
  p.material = read_material(t);
  return p;
}

std::size_t node_count(const PrimitiveParams& params) {
  if (std::holds_alternative<CubeParams>(params)) return 8;
  if (std::holds_alternative<TetrahedronParams>(params)) return 4;
  const auto& cells = std::get<LatticeParams>(params).cells;
  return static_cast<std::size_t>(cells[0] + 1) * static_cast<std::size_t>(cells[1] + 1) *
         static_cast<std::size_t>(cells[2] + 1);
}

template <class Read>
void collect(const Errors& err, const toml::table& root, std::string_view name,
             std::initializer_list<std::string_view> keys, Read read, std::vector<Primitive>& out) {
  const auto entries = table_array(err, root, name);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const TableReader t(err, *entries[i].first, index_path(name, i), entries[i].second, keys);
    Primitive p{entries[i].second, t.path(), read(t), 0};
    p.node_count = node_count(p.params);
    out.push_back(std::move(p));
  }
}

// toml++ keeps no order across different arrays, so file order comes from positions
std::vector<Primitive> read_primitives(const Errors& err, const toml::table& root) {
  std::vector<Primitive> primitives;
  collect(err, root, "cube", {"center", "size", "mass", "k", "velocity", "b", "c"}, read_cube, primitives);
  collect(err, root, "lattice",
          {"center", "cells", "cell_size", "mass_per_node", "k", "velocity", "b", "c"}, read_lattice,
          primitives);
  collect(err, root, "tetrahedron", {"center", "size", "mass", "k", "velocity", "b", "c"},
          read_tetrahedron, primitives);
  std::stable_sort(primitives.begin(), primitives.end(), [](const Primitive& a, const Primitive& b) {
    return a.at.line != b.at.line ? a.at.line < b.at.line : a.at.column < b.at.column;
  });
  return primitives;
}

void append_primitive(ModelSpec& spec, const Primitive& p) {
  std::visit(
      [&](const auto& params) {
        using P = std::decay_t<decltype(params)>;
        if constexpr (std::is_same_v<P, CubeParams>) add_cube(spec, params);
        if constexpr (std::is_same_v<P, LatticeParams>) add_lattice(spec, params);
        if constexpr (std::is_same_v<P, TetrahedronParams>) add_tetrahedron(spec, params);
      },
      p.params);
}

// explicit masses first, then every primitive's nodes in file order
std::size_t total_masses(const Errors& err, std::size_t explicit_masses, const std::vector<Primitive>& primitives) {
  std::size_t total = explicit_masses;
  for (const auto& p : primitives) {
    total += p.node_count;
    if (total > kMaxMasses)
      err.fail(p.at, p.path, "the scene exceeds " + std::to_string(kMaxMasses) + " masses");
  }
  if (total == 0)
    err.fail(kStartOfFile, "mass",
             "the scene has no masses (add [[mass]], [[cube]], [[lattice]] or [[tetrahedron]] entries)");
  return total;
}

// ---------------------------------------------------------------- springs

std::string explicit_masses_note(std::size_t explicit_masses) {
  if (explicit_masses == 0) return "the scene has no explicit [[mass]] entries";
  return "the scene has " + std::to_string(explicit_masses) + " explicit [[mass]] entr" +
         (explicit_masses == 1 ? "y, numbered 0" : "ies, numbered 0.." + std::to_string(explicit_masses - 1));
}

std::int32_t read_end(const TableReader& t, const toml::node& n, std::size_t index,
                      std::size_t explicit_masses, std::size_t total) {
  const std::string path = index_path(t.path_of("ends"), index);
  const Position at = t.position_of(n);
  const std::int64_t mass = read_integer(t.errors(), n, path, at);
  if (mass >= 0 && static_cast<std::size_t>(mass) < explicit_masses) return static_cast<std::int32_t>(mass);
  if (mass >= 0 && static_cast<std::size_t>(mass) < total)
    t.errors().fail(at, path,
                    "mass " + std::to_string(mass) + " is a node of a primitive; springs may only name "
                    "explicit [[mass]] entries because primitive node numbers are not stable (" +
                        explicit_masses_note(explicit_masses) + ")");
  t.errors().fail(at, path, "mass " + std::to_string(mass) + " does not exist (" +
                                explicit_masses_note(explicit_masses) + ")");
}

double distance(const Vec3& p, const Vec3& q) {
  const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

SpringSpec read_spring(const TableReader& t, const std::vector<MassSpec>& masses, std::size_t total) {
  const toml::node& ends_node = t.required("ends");
  const toml::array& ends = read_array(t.errors(), ends_node, t.path_of("ends"), t.position_of(ends_node), 2,
                                       "integer mass indices");
  SpringSpec s;
  s.a = read_end(t, ends[0], 0, masses.size(), total);
  s.b = read_end(t, ends[1], 1, masses.size(), total);
  if (s.a == s.b) t.fail(ends_node, "ends", "both ends are mass " + std::to_string(s.a));
  const double length = distance(masses[s.a].position, masses[s.b].position);
  if (length == 0.0)
    t.fail(ends_node, "ends",
           "zero-length spring: masses " + std::to_string(s.a) + " and " + std::to_string(s.b) +
               " are both at " + format_vec3(masses[s.a].position));
  s.k = t.required_number("k", Bound::positive);
  s.rest = t.number("rest", length, Bound::positive);
  s.amplitude = t.number("b", s.amplitude, Bound::amplitude);
  s.phase = t.number("c", s.phase);
  s.cable = t.boolean("cable", s.cable);
  return s;
}

void read_springs(const Errors& err, const toml::table& root, std::size_t total, ModelSpec& spec) {
  const auto entries = table_array(err, root, "spring");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const TableReader t(err, *entries[i].first, index_path("spring", i), entries[i].second,
                        {"ends", "k", "rest", "b", "c", "cable"});
    spec.springs.push_back(read_spring(t, spec.masses, total));
  }
}

// ---------------------------------------------------------------- document

toml::table parse_toml(const Errors& err, std::string_view text, std::string_view source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    err.fail(region_start(e.source(), kStartOfFile), "syntax error", e.description());
  }
}

}  // namespace

Scene parse_scene(std::string_view text, std::string_view source) {
  const Errors err(source);
  const toml::table root = parse_toml(err, text, source);
  check_top_level(err, root);

  Scene scene;
  scene.source = std::string(source);
  scene.text = std::string(text);
  ModelSpec& spec = scene.spec;
  spec.sim = read_simulation(err, root);
  spec.ground = read_ground(err, root);
  check_meta(err, root);

  // numbering: explicit masses, then primitive nodes; explicit springs, then primitive springs
  read_masses(err, root, spec);
  const std::vector<Primitive> primitives = read_primitives(err, root);
  const std::size_t total = total_masses(err, spec.masses.size(), primitives);
  read_springs(err, root, total, spec);
  for (const auto& p : primitives) append_primitive(spec, p);

  // last guard: anything the checks above missed still must not reach the model
  if (auto problem = validate(spec); !problem.empty()) throw SceneError(err.source() + ": " + problem);
  return scene;
}

}  // namespace springbok
