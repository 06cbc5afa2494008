#include "core/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/file_text.hpp"
#include "core/primitives.hpp"
#include "core/strict_toml.hpp"

namespace springbok {

namespace {

// numbers as format_number() writes them
std::string format_vec3(const Vec3& v) {
  std::ostringstream out;
  out << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return out.str();
}

// constraints on a number, checked where it is read so the message points at it
enum class Bound { any, positive, non_negative, fraction, amplitude };

void check_bound(const TableReader& t, std::string_view key, double v, Bound bound) {
  const std::string got = ", got " + format_number(v);
  switch (bound) {
    case Bound::any: return;
    case Bound::positive:
      if (!(v > 0.0)) t.fail(key, "must be > 0" + got);
      return;
    case Bound::non_negative:
      if (!(v >= 0.0)) t.fail(key, "must be >= 0" + got);
      return;
    case Bound::fraction:
      if (!(v > 0.0 && v <= 1.0)) t.fail(key, "must be in (0, 1]" + got);
      return;
    case Bound::amplitude:
      if (!(std::abs(v) < 1.0)) t.fail(key, "must satisfy |b| < 1" + got);
      return;
  }
}

double bounded_number(const TableReader& t, std::string_view key, double fallback, Bound bound) {
  const std::optional<double> v = t.optional_number(key);
  if (!v) return fallback;
  check_bound(t, key, *v, bound);
  return *v;
}

double required_number(const TableReader& t, std::string_view key, Bound bound) {
  t.required(key);
  return bounded_number(t, key, 0.0, bound);
}

constexpr std::array<std::string_view, 8> kTopLevelTables{
    "simulation", "ground", "meta", "mass", "spring", "cube", "lattice", "tetrahedron"};

void check_top_level(const Errors& err, const toml::table& root) {
  for (const auto& [key, value] : root) {
    const auto name = key.str();
    if (std::find(kTopLevelTables.begin(), kTopLevelTables.end(), name) != kTopLevelTables.end()) continue;
    const bool is_table = value.is_table() || value.is_array_of_tables();
    err.fail(position_or(key.source(), position_or(value, kStartOfFile)), name,
             std::string(is_table ? "unknown table" : "unknown top-level key") +
                 " (valid tables: [simulation], [ground], [meta], [[mass]], [[spring]], [[cube]], "
                 "[[lattice]], [[tetrahedron]])");
  }
}

// ---------------------------------------------------------------- simulation, ground, meta

// a placeholder dt until resolve_time_step picks one for dt = "auto"
constexpr double kPlaceholderDt = 1e-4;

double read_dt(const TableReader& t, TimeStepRule& rule) {
  const toml::node& n = t.required("dt");
  if (const auto* text = n.as_string()) {
    if (text->get() != "auto")
      t.fail("dt", "expected a number [s] or \"auto\", got the string \"" + text->get() + "\"");
    rule.automatic = true;
    return kPlaceholderDt;
  }
  return required_number(t, "dt", Bound::positive);
}

SimulationParams read_simulation(const Errors& err, const toml::table& root, TimeStepRule& rule) {
  const TableReader t = top_level_table(
      err, root, "simulation",
      {"dt", "dt_fraction", "allow_unstable_dt", "duration", "integrator", "gravity", "damping",
       "damping_per_second", "drag", "omega", "breathing_ramp"});
  if (!t.present())
    err.fail(kStartOfFile, "simulation", "missing required table [simulation] (it needs dt and duration)");
  SimulationParams sim;
  sim.dt = read_dt(t, rule);
  const Position dt_at = t.position_of(t.required("dt"));
  rule.dt_origin = err.source() + ":" + std::to_string(dt_at.line) + ":" + std::to_string(dt_at.column) +
                   ": " + t.path_of("dt");
  if (t.has("dt_fraction") && !rule.automatic) t.fail("dt_fraction", "only applies with dt = \"auto\"");
  rule.fraction = bounded_number(t, "dt_fraction", rule.fraction, Bound::fraction);
  rule.allow_unstable = t.boolean("allow_unstable_dt", rule.allow_unstable);
  sim.duration = required_number(t, "duration", Bound::non_negative);
  sim.integrator = t.choice("integrator", sim.integrator, "integrator",
                            std::span<const NameTable<Integrator>>(kIntegratorNames));
  sim.gravity = t.vec3("gravity", sim.gravity);
  if (t.has("damping") && t.has("damping_per_second"))
    t.fail("damping_per_second",
           "give either damping (a factor per step) or damping_per_second (a factor per second), not both");
  sim.damping = bounded_number(t, "damping", sim.damping, Bound::fraction);
  if (t.has("damping_per_second"))
    rule.damping_per_second = bounded_number(t, "damping_per_second", 1.0, Bound::fraction);
  sim.drag = bounded_number(t, "drag", sim.drag, Bound::non_negative);
  sim.omega = t.number("omega", sim.omega);
  sim.breathing_ramp = bounded_number(t, "breathing_ramp", sim.breathing_ramp, Bound::non_negative);
  return sim;
}

// the table's presence is what turns the ground on
GroundParams read_ground(const Errors& err, const toml::table& root) {
  GroundParams ground;
  const TableReader t = top_level_table(err, root, "ground", {"stiffness", "mu_s", "mu_k", "normal"});
  if (!t.present()) return ground;
  ground.enabled = true;
  ground.stiffness = bounded_number(t, "stiffness", ground.stiffness, Bound::positive);
  ground.mu_s = bounded_number(t, "mu_s", ground.mu_s, Bound::non_negative);
  ground.mu_k = bounded_number(t, "mu_k", ground.mu_k, Bound::non_negative);
  ground.normal = t.choice("normal", ground.normal, "friction normal",
                           {{"applied", FrictionNormal::applied}, {"reaction", FrictionNormal::reaction}});
  return ground;
}

// informational only: type-checked, then dropped
void check_meta(const Errors& err, const toml::table& root) {
  const TableReader t = top_level_table(err, root, "meta", {"name", "description"});
  t.string("name");
  t.string("description");
}

// ---------------------------------------------------------------- masses

std::array<bool, 3> read_locked(const TableReader& t) {
  std::array<bool, 3> locked{false, false, false};
  const toml::node* n = t.find("locked");
  if (!n) return locked;
  const auto* arr = n->as_array();
  if (!arr) t.fail("locked", "expected an array of axis names (\"x\", \"y\", \"z\"), got " + type_name(*n));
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
    const TableReader t(err, entries[i].first, index_path("mass", i), entries[i].second,
                        {"position", "mass", "velocity", "fixed", "locked"});
    MassSpec m;
    m.position = t.required_vec3("position");
    m.mass = required_number(t, "mass", Bound::positive);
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

// A field of core/spring_attributes.hpp from its key, `fallback` when absent.
enum class Need { required, optional };

double read_field(const TableReader& t, std::string_view key, double fallback, Bound bound, Need need) {
  if (need == Need::required) t.required(key);
  return bounded_number(t, key, fallback, bound);
}

bool read_field(const TableReader& t, std::string_view key, bool fallback, Bound, Need need) {
  if (need == Need::required) t.required(key);
  return t.boolean(key, fallback);
}

SpringMaterial read_material(const TableReader& t) {
  SpringMaterial m;
#define SPRINGBOK_READ_MATERIAL(type, member, key, fallback, bound, material, need, what) \
  SPRINGBOK_IF_MATERIAL_##material(m.member = read_field(t, key, m.member, Bound::bound, Need::optional);)
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_READ_MATERIAL)
#undef SPRINGBOK_READ_MATERIAL
  return m;
}

// A primitive's keys: its own, then its material's.
std::vector<std::string_view> with_material_keys(std::initializer_list<std::string_view> own) {
  std::vector<std::string_view> keys(own);
#define SPRINGBOK_MATERIAL_KEY(type, member, key, fallback, bound, material, need, what) \
  SPRINGBOK_IF_MATERIAL_##material(keys.push_back(key);)
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_MATERIAL_KEY)
#undef SPRINGBOK_MATERIAL_KEY
  return keys;
}

// a cube and a tetrahedron are given alike: a centre, an edge length and a total mass
template <class Solid>
Solid read_solid(const TableReader& t) {
  Solid p;
  p.center = t.required_vec3("center");
  p.size = bounded_number(t, "size", p.size, Bound::positive);
  p.mass = bounded_number(t, "mass", p.mass, Bound::positive);
  p.velocity = t.vec3("velocity", p.velocity);
  p.material = read_material(t);
  return p;
}

// node indices are 32-bit, so a lattice must stay below that many nodes
constexpr std::size_t kMaxMasses = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());

std::array<int, 3> read_cells(const TableReader& t) {
  const toml::node& n = t.required("cells");
  const std::string path = t.path_of("cells");
  const toml::array& arr = t.as_array(n, path, 3, "integers [nx, ny, nz]");
  std::array<int, 3> cells{};
  double nodes = 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string entry_path = index_path(path, i);
    const Position at = t.position_of(arr[i]);
    const std::int64_t count = t.as_integer(arr[i], entry_path);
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
  p.cell_size = bounded_number(t, "cell_size", p.cell_size, Bound::positive);
  p.mass_per_node = bounded_number(t, "mass_per_node", p.mass_per_node, Bound::positive);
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

// the springs add_cube, add_lattice and add_tetrahedron make (core/primitives.hpp)
double spring_count(const PrimitiveParams& params) {
  if (std::holds_alternative<CubeParams>(params)) return 28;
  if (std::holds_alternative<TetrahedronParams>(params)) return 6;
  return lattice_springs(std::get<LatticeParams>(params).cells);
}

template <class Read>
void collect(const Errors& err, const toml::table& root, std::string_view name,
             std::initializer_list<std::string_view> own_keys, Read read, std::vector<Primitive>& out) {
  const std::vector<std::string_view> keys = with_material_keys(own_keys);
  const auto entries = table_array(err, root, name);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const TableReader t(err, entries[i].first, index_path(name, i), entries[i].second, keys);
    Primitive p{entries[i].second, t.path(), read(t), 0};
    p.node_count = node_count(p.params);
    out.push_back(std::move(p));
  }
}

// toml++ keeps no order across different arrays, so file order comes from positions
std::vector<Primitive> read_primitives(const Errors& err, const toml::table& root) {
  std::vector<Primitive> primitives;
  collect(err, root, "cube", {"center", "size", "mass", "velocity"}, read_solid<CubeParams>, primitives);
  collect(err, root, "lattice", {"center", "cells", "cell_size", "mass_per_node", "velocity"}, read_lattice,
          primitives);
  collect(err, root, "tetrahedron", {"center", "size", "mass", "velocity"}, read_solid<TetrahedronParams>,
          primitives);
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

// A scene that would not fit in memory is refused before it is built, naming
// its largest primitive: else the kernel kills the process, without a word.
void check_memory(const Errors& err, const toml::table& root, const std::vector<Primitive>& primitives,
                  std::size_t masses, double available) {
  if (!(available > 0.0) || primitives.empty()) return;
  double springs = static_cast<double>(table_array(err, root, "spring").size());
  const Primitive* largest = &primitives.front();
  for (const Primitive& p : primitives) {
    if (p.node_count > largest->node_count) largest = &p;
    springs += spring_count(p.params);
  }
  const double needed = simulation_bytes(static_cast<double>(masses), springs);
  if (needed <= available) return;
  char text[200];
  std::snprintf(text, sizeof text,
                "the scene would take about %.3g GB to simulate (%.3g M masses, %.3g M springs), more than the "
                "%.3g GB available",
                needed / 1e9, masses / 1e6, springs / 1e6, available / 1e9);
  err.fail(largest->at, largest->path, text);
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
  const std::int64_t mass = t.as_integer(n, path);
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
  const toml::array& ends = t.as_array(ends_node, t.path_of("ends"), 2, "integer mass indices");
  SpringSpec s;
  s.a = read_end(t, ends[0], 0, masses.size(), total);
  s.b = read_end(t, ends[1], 1, masses.size(), total);
  if (s.a == s.b) t.fail("ends", "both ends are mass " + std::to_string(s.a));
  const double length = distance(masses[s.a].position, masses[s.b].position);
  if (length == 0.0)
    t.fail("ends", "zero-length spring: masses " + std::to_string(s.a) + " and " + std::to_string(s.b) +
                       " are both at " + format_vec3(masses[s.a].position));
  s.rest = length;  // the rest length a [[spring]] does not give
#define SPRINGBOK_READ_FIELD(type, member, key, fallback, bound, material, need, what) \
  s.member = read_field(t, key, s.member, Bound::bound, Need::need);
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_READ_FIELD)
#undef SPRINGBOK_READ_FIELD
  return s;
}

constexpr std::string_view kSpringKeys[] = {
    "ends",
#define SPRINGBOK_SPRING_KEY(type, member, key, fallback, bound, material, need, what) key,
    SPRINGBOK_SPRING_FIELDS(SPRINGBOK_SPRING_KEY)
#undef SPRINGBOK_SPRING_KEY
};

void read_springs(const Errors& err, const toml::table& root, std::size_t total, ModelSpec& spec) {
  const auto entries = table_array(err, root, "spring");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const TableReader t(err, entries[i].first, index_path("spring", i), entries[i].second, kSpringKeys);
    spec.springs.push_back(read_spring(t, spec.masses, total));
  }
}

}  // namespace

Scene parse_scene(std::string_view text, std::string_view source, const SceneOptions& options) {
  const ErrorsAs<SceneError> err(source);
  const toml::table root = parse_toml(err, text, source);
  check_top_level(err, root);

  Scene scene;
  scene.source = std::string(source);
  scene.text = std::string(text);
  ModelSpec& spec = scene.spec;
  spec.sim = read_simulation(err, root, scene.time_step);
  spec.ground = read_ground(err, root);
  check_meta(err, root);

  // numbering: explicit masses, then primitive nodes; explicit springs, then primitive springs
  read_masses(err, root, spec);
  const std::vector<Primitive> primitives = read_primitives(err, root);
  const std::size_t total = total_masses(err, spec.masses.size(), primitives);
  check_memory(err, root, primitives, total, options.memory_available);
  read_springs(err, root, total, spec);
  for (const auto& p : primitives) append_primitive(spec, p);

  // last guard: anything the checks above missed still must not reach the model
  if (auto problem = validate(spec); !problem.empty()) throw SceneError(err.source() + ": " + problem);
  if (options.resolve_time_step) resolve_time_step(scene);
  return scene;
}

Scene load_scene_file(const std::string& path, const SceneOptions& options) {
  const FileText file = read_file_text(path);
  if (file.error)
    throw SceneFileError(path + ": cannot open the scene file (" + open_problem(file.error) + ")", file.error);
  return parse_scene(file.text, path, options);
}

}  // namespace springbok
