#include "evolution/config_file.hpp"

#include <algorithm>
#include <cmath>

#include "core/damping.hpp"
#include "core/file_text.hpp"
#include "core/scene.hpp"
#include "core/strict_toml.hpp"
#include "evolution/toml_reader.hpp"

namespace springbok {

namespace {

std::string read_text(const std::filesystem::path& path, const Errors& err, Position at,
                      std::string_view key) {
  FileText file = read_file_text(path);
  if (file.error) err.fail(at, key, "cannot open " + path.string() + " (" + open_problem(file.error) + ")");
  return std::move(file.text);
}

constexpr std::string_view kTables[] = {"meta",       "run",    "workers", "algorithm", "migration",
                                        "fitness",    "simulation", "ground", "genome", "body"};

void check_top_level(const Errors& err, const toml::table& root) {
  for (const auto& [key, value] : root) {
    if (std::find(std::begin(kTables), std::end(kTables), key.str()) != std::end(kTables)) continue;
    err.fail(position_or(key.source(), position_or(value, kStartOfFile)), key.str(),
             std::string(value.is_table() ? "unknown table" : "unknown top-level key") +
                 " (valid tables: [meta], [run], [workers], [algorithm], [migration], [fitness], [simulation], [ground], "
                 "[genome], [body])");
  }
}

// ---------------------------------------------------------------- tables

void read_meta(const Errors& err, const toml::table& root) {
  const TableReader t = top_level_table(err, root, "meta", {"name", "description"});
  t.string("name");
  t.string("description");
}

void read_run(const Errors& err, const toml::table& root, RunConfig& r) {
  const TableReader t = top_level_table(err, root, "run",
                                        {"seed", "generations", "max_evaluations", "islands", "population", "threads"});
  const std::int64_t seed = t.integer("seed", static_cast<std::int64_t>(r.seed));
  if (seed < 0) t.fail("seed", "must be >= 0, got " + std::to_string(seed));
  r.seed = static_cast<std::uint64_t>(seed);
  r.generations = t.small_integer("generations", r.generations);
  const std::int64_t cap = t.integer("max_evaluations", static_cast<std::int64_t>(r.max_evaluations));
  if (cap < 0) t.fail("max_evaluations", "must be >= 0 (0: no cap), got " + std::to_string(cap));
  r.max_evaluations = static_cast<std::uint64_t>(cap);
  r.islands = t.small_integer("islands", r.islands);
  r.population = t.small_integer("population", r.population);
  r.threads = t.small_integer("threads", r.threads);
}

void read_workers(const Errors& err, const toml::table& root, WorkersConfig& w) {
  const TableReader t = top_level_table(err, root, "workers", {"hang_after", "hang_floor"});
  w.hang_after = t.number("hang_after", w.hang_after);
  w.hang_floor = t.number("hang_floor", w.hang_floor);
}

void read_algorithm(const Errors& err, const toml::table& root, AlgorithmConfig& a) {
  const TableReader t = top_level_table(err, root, "algorithm",
                                        {"name", "tournament", "elitism", "crossover_rate", "mutation_rate", "survival"});
  a.name = t.choice("name", a.name, "value", std::span<const NameTable<Algorithm>>(kAlgorithmNames));
  a.tournament = t.small_integer("tournament", a.tournament);
  a.elitism = t.small_integer("elitism", a.elitism);
  a.crossover_rate = t.number("crossover_rate", a.crossover_rate);
  a.mutation_rate = t.number("mutation_rate", a.mutation_rate);
  a.survival = t.choice("survival", a.survival, "value",
                        {{"generational", Survival::generational}, {"afpo", Survival::afpo}});
}

void read_migration(const Errors& err, const toml::table& root, MigrationConfig& m) {
  const TableReader t =
      top_level_table(err, root, "migration", {"every", "migrants", "topology", "emigrants", "replace"});
  m.every = t.small_integer("every", m.every);
  m.migrants = t.small_integer("migrants", m.migrants);
  m.topology = t.choice("topology", m.topology, "value",
                        {{"ring", Topology::ring}, {"fully_connected", Topology::fully_connected},
                         {"random", Topology::random}});
  m.emigrants = t.choice("emigrants", m.emigrants, "value",
                         {{"best", EmigrantPolicy::best}, {"random", EmigrantPolicy::random}});
  m.replace = t.choice("replace", m.replace, "value",
                       {{"worst", ReplacementPolicy::worst}, {"random", ReplacementPolicy::random},
                        {"if_better", ReplacementPolicy::if_better}});
}

void read_fitness(const Errors& err, const toml::table& root, FitnessConfig& f) {
  const TableReader t =
      top_level_table(err, root, "fitness", {"settle", "duration", "per_body_length", "robust", "noise_draws", "robust_rule"});
  f.settle = t.number("settle", f.settle);
  f.duration = t.number("duration", f.duration);
  f.per_body_length = t.boolean("per_body_length", f.per_body_length);
  f.noise_draws = t.small_integer("noise_draws", f.noise_draws);
  const toml::node* robust = t.find("robust");
  f.robust_rule = t.choice("robust_rule", f.robust_rule, "value", std::span<const NameTable<RobustRule>>(kRobustRuleNames));
  if (!robust) {
    t.forbid("noise_draws", "used when fitness.robust lists \"spring_noise\" only");
    t.forbid("robust_rule", "used when fitness.robust lists perturbations only");
    return;
  }
  const auto* list = robust->as_array();
  if (!list) t.fail("robust", "expected an array of perturbations (" + names_in(kPerturbationNames) + "), got " + type_name(*robust));
  f.robust.clear();
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& entry = *list->get(i);
    const std::string path = index_path(t.path_of("robust"), i);
    const auto name = entry.value<std::string>();
    const auto p = name ? value_in(kPerturbationNames, *name) : std::nullopt;
    if (!p)
      t.errors().fail(t.position_of(entry), path,
                      "expected one of " + names_in(kPerturbationNames) + ", got " +
                          (name ? "\"" + *name + "\"" : type_name(entry)));
    if (std::find(f.robust.begin(), f.robust.end(), *p) != f.robust.end())
      t.errors().fail(t.position_of(entry), path, "\"" + *name + "\" is listed twice");
    f.robust.push_back(*p);
  }
  if (std::find(f.robust.begin(), f.robust.end(), Perturbation::spring_noise) == f.robust.end())
    t.forbid("noise_draws", "used when fitness.robust lists \"spring_noise\" only");
}

void read_physics(const Errors& err, const toml::table& root, PhysicsConfig& p) {
  const TableReader s = top_level_table(err, root, "simulation",
                                        {"dt", "integrator", "gravity", "damping", "damping_per_second", "drag",
                                         "duration", "omega"});
  s.forbid("duration", "set by the fitness: use fitness.settle and fitness.duration");
  s.forbid("omega", "a gene: use genome.omega (a number keeps it fixed)");
  p.sim.dt = s.number("dt", p.sim.dt);
  p.sim.integrator = s.choice("integrator", p.sim.integrator, "value",
                              std::span<const NameTable<Integrator>>(kIntegratorNames));
  p.sim.gravity = s.vec3("gravity", p.sim.gravity);
  if (s.has("damping") && s.has("damping_per_second"))
    s.fail("damping_per_second",
           "give either damping (a factor per step) or damping_per_second (a factor per second), not both");
  p.sim.damping = s.number("damping", p.sim.damping);
  // the same physics at any dt: the factor per step follows from the one per second
  if (s.has("damping_per_second")) {
    const double per_second = s.number("damping_per_second", 1.0);
    if (!(per_second > 0.0 && per_second <= 1.0)) s.fail("damping_per_second", "must be in (0, 1]");
    p.sim.damping = damping_per_step(per_second, p.sim.dt);
  }
  p.sim.drag = s.number("drag", p.sim.drag);

  const TableReader g = top_level_table(err, root, "ground", {"enabled", "stiffness", "mu_s", "mu_k", "normal"});
  p.ground.enabled = g.boolean("enabled", p.ground.enabled);
  p.ground.stiffness = g.number("stiffness", p.ground.stiffness);
  p.ground.mu_s = g.number("mu_s", p.ground.mu_s);
  p.ground.mu_k = g.number("mu_k", p.ground.mu_k);
  p.ground.normal = g.choice("normal", p.ground.normal, "value",
                             {{"applied", FrictionNormal::applied}, {"reaction", FrictionNormal::reaction}});
}

void read_genome(const Errors& err, const toml::table& root, GenomeConfig& g) {
  const TableReader t = top_level_table(err, root, "genome",
                                        {"kind", "k", "b", "c", "omega", "sigma", "materials", "evolve_table",
                                         "damping_ratio", "encoding", "grid", "fill", "spheres", "radius", "weight", "hidden_nodes"});
  if (!t.present()) err.fail(kStartOfFile, "genome", "missing required table [genome] (it needs kind)");
  if (!t.has("kind")) err.fail(t.position(), "genome.kind", "missing required key (gait, materials or morphology)");
  g.kind = t.choice("kind", g.kind, "value", std::span<const NameTable<GenomeKind>>(kGenomeKindNames));
  g.k = range(t, "k", g.k);
  g.b = range(t, "b", g.b);
  g.c = range(t, "c", g.c);
  g.omega = range_or_value(t, "omega", g.omega);
  g.sigma = t.number("sigma", g.sigma);

  if (g.kind == GenomeKind::gait) {
    for (const auto key : {"materials", "evolve_table"}) t.forbid(key, "not used by kind \"gait\"");
    t.forbid("damping_ratio", "a property of the material table, which kind \"gait\" has not: give the body "
                              "scene's springs a dashpot");
  }
  g.materials = t.small_integer("materials", g.materials);
  g.evolve_table = t.boolean("evolve_table", g.evolve_table);
  g.damping_ratio = t.number("damping_ratio", g.damping_ratio);
  if (!(g.damping_ratio >= 0.0) || !std::isfinite(g.damping_ratio))
    t.fail("damping_ratio", "must be >= 0 (0: no dashpots), got " + format_number(g.damping_ratio));

  if (g.kind != GenomeKind::morphology) {
    for (const auto key : {"encoding", "grid", "fill", "spheres", "radius", "weight", "hidden_nodes"})
      t.forbid(key, "used by kind \"morphology\" only (the body is [body] cells)");
    return;
  }
  g.encoding = t.choice("encoding", g.encoding, "value",
                        std::span<const NameTable<MorphologyEncoding>>(kMorphologyEncodingNames));
  g.grid = int3(t, "grid", g.grid);
  if (g.encoding != MorphologyEncoding::direct) t.forbid("fill", "used by encoding \"direct\" only");
  if (g.encoding != MorphologyEncoding::spheres)
    for (const auto key : {"spheres", "radius"}) t.forbid(key, "used by encoding \"spheres\" only");
  if (g.encoding != MorphologyEncoding::cppn)
    for (const auto key : {"weight", "hidden_nodes"}) t.forbid(key, "used by encoding \"cppn\" only");
  switch (g.encoding) {
    case MorphologyEncoding::direct: g.fill = t.number("fill", g.fill); break;
    case MorphologyEncoding::spheres: {
      const auto [lo, hi] = int_pair(t, "spheres", {g.min_spheres, g.max_spheres});
      g.min_spheres = lo;
      g.max_spheres = hi;
      g.radius = range(t, "radius", g.radius);
      break;
    }
    case MorphologyEncoding::cppn:
      g.weight = range(t, "weight", g.weight);
      g.hidden_nodes = t.small_integer("hidden_nodes", g.hidden_nodes);
      break;
  }
}

void read_body(const Errors& err, const toml::table& root, GenomeKind kind,
               const std::filesystem::path& base_dir, BodyConfig& b) {
  const TableReader t = top_level_table(err, root, "body", {"scene", "cells", "cell_size", "mass_per_node"});
  switch (kind) {
    case GenomeKind::gait:
      if (t.has("scene"))
        for (const auto key : {"cells", "cell_size", "mass_per_node"})
          t.forbid(key, "not used with body.scene (the scene gives the body)");
      break;
    case GenomeKind::materials:
      t.forbid("scene", "kind \"materials\" needs a block of cells (body.cells), not a scene");
      if (!t.has("cells")) err.fail(t.position(), "body.cells", "missing required key: kind \"materials\" colours a block of [nx, ny, nz] cells");
      break;
    case GenomeKind::morphology:
      t.forbid("scene", "kind \"morphology\" grows its own body (genome.grid)");
      t.forbid("cells", "kind \"morphology\" grows its own body: its grid is genome.grid");
      break;
  }
  b.cells = int3(t, "cells", b.cells);
  b.cell_size = t.number("cell_size", b.cell_size);
  b.mass_per_node = t.number("mass_per_node", b.mass_per_node);

  // the scene's masses and springs are the body; its [simulation] and [ground]
  // give way to the config's, so that one file holds a run's physics
  if (const auto scene = t.string("scene")) {
    b.scene = *scene;
    const std::filesystem::path path = base_dir / *scene;
    const Position at = t.position_of(*t.find("scene"));
    try {
      const Scene parsed = parse_scene(read_text(path, err, at, "body.scene"), path.string());
      b.scene_body.masses = parsed.spec.masses;
      b.scene_body.springs = parsed.spec.springs;
    } catch (const SceneError& e) {
      err.fail(at, "body.scene", e.what());
    }
  }
}

// where validate()'s field is in the file; its table, or the top, when the key is absent
Position field_position(const toml::table& root, const std::string& field) {
  if (const toml::node* n = root.at_path(field).node()) return position_or(*n, kStartOfFile);
  const std::string table = field.substr(0, field.find('.'));
  if (const toml::node* n = root.get(table)) return position_or(*n, kStartOfFile);
  return kStartOfFile;
}

}  // namespace

EvolutionConfig parse_config(std::string_view text, std::string_view source, const std::filesystem::path& base_dir) {
  const ErrorsAs<ConfigError> err(source);
  const toml::table root = parse_toml(err, text, source);
  check_top_level(err, root);

  EvolutionConfig c = default_config();
  read_meta(err, root);
  read_run(err, root, c.run);
  read_workers(err, root, c.workers);
  read_algorithm(err, root, c.algorithm);
  read_migration(err, root, c.migration);
  read_fitness(err, root, c.fitness);
  read_physics(err, root, c.physics);
  read_genome(err, root, c.genome);
  read_body(err, root, c.genome.kind, base_dir, c.body);

  if (const auto problem = validate(c)) err.fail(field_position(root, problem->field), problem->field, problem->problem);
  return c;
}

EvolutionConfig load_config(const std::filesystem::path& path) {
  const FileText file = read_file_text(path);
  if (file.error)
    throw ConfigFileError(path.string() + ": cannot open the config file (" + open_problem(file.error) + ")",
                          file.error);
  return parse_config(file.text, path.string(), path.parent_path());
}

}  // namespace springbok
