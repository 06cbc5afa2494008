// springbok.load_config and springbok.Config: a run config's genomes in
// Python (python/genome_values.hpp gives their forms), drawn at random,
// checked, decoded to a scene and evaluated with the run's fitness. An
// evaluation is the workers' own (body/evaluator.hpp, LocalEvaluator), so its
// figure is the one `springbok evolve` records for the genome, bit for bit.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "body/evaluator.hpp"
#include "core/scene.hpp"
#include "core/scene_writer.hpp"
#include "evolution/algorithm.hpp"
#include "evolution/config_file.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/config_object.hpp"
#include "python/errors.hpp"
#include "python/genome_values.hpp"
#include "run/champion_scene.hpp"
#include "run/evolve_summary.hpp"

namespace springbok::python {

namespace {

// A config file that cannot be opened is an OSError (errors.cpp)
ConfigObject load(const std::filesystem::path& file) { return make_config_object(load_config(file), file.string()); }

// `value` as a valid genome of the config's space, else a ValueError naming `argument`
Genome checked_genome(const ConfigObject& c, py::handle value, const std::string& argument) {
  Genome g = genome_from_python(value, c.sample, argument);
  if (const std::string problem = c.space->check(g); !problem.empty())
    throw std::invalid_argument(argument + ": " + problem);
  return g;
}

// A batch: a list of genomes, or for a gait an (n, 3 n_springs + 1) array.
std::vector<Genome> checked_batch(const ConfigObject& c, py::handle genomes) {
  if (py::isinstance<py::dict>(genomes))
    throw std::invalid_argument("genomes: expected a batch (a list of genomes), got one genome (a dict)");
  if (py::isinstance<py::array>(genomes) && py::reinterpret_borrow<py::array>(genomes).ndim() != 2)
    throw std::invalid_argument("genomes: expected a list of genomes or an array of shape (n, genome_length), got " +
                                std::to_string(py::reinterpret_borrow<py::array>(genomes).ndim()) + " dimensions");
  if (!py::isinstance<py::iterable>(genomes))
    throw std::invalid_argument("genomes: expected a list of genomes, got " +
                                std::string(py::str(py::type::of(genomes).attr("__name__"))));
  std::vector<Genome> batch;
  for (py::handle item : py::iter(genomes))
    batch.push_back(checked_genome(c, item, "genomes[" + std::to_string(batch.size()) + "]"));
  return batch;
}

py::object random_genomes(const ConfigObject& c, std::size_t n, std::optional<std::uint64_t> seed,
                          std::uint32_t island) {
  py::list out;
  for (const Individual& ind : initial_population(island, n, *c.space, seed.value_or(c.config.run.seed)))
    out.append(genome_to_python(ind.genome));
  if (!std::holds_alternative<GaitGenome>(c.sample)) return out;
  const auto length = static_cast<py::ssize_t>(3 * std::get<GaitGenome>(c.sample).k.size() + 1);
  if (n == 0) return py::array_t<double>(std::vector<py::ssize_t>{0, length});
  return py::module_::import("numpy").attr("stack")(out);
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

Scene decode(const ConfigObject& c, py::handle genome) {
  const Genome g = checked_genome(c, genome, "genome");
  const std::string description = "a " + kind_name(c.config.genome) +
                                  " genome of " + c.source + ": settles for " + seconds_text(c.config.fitness.settle) +
                                  " s, then measured for " + seconds_text(c.config.fitness.duration) + " s";
  return parse_scene(write_scene(evaluation_run_spec(c.config.fitness, *c.space, g), "genome", description),
                     "<genome of " + c.source + ">");
}

py::dict evaluate(const ConfigObject& c, py::handle genomes, int threads) {
  if (threads < 0) throw std::invalid_argument("threads: " + std::to_string(threads) + " is negative (0: OpenMP's default)");
  std::vector<Candidate> batch;
  for (Genome& g : checked_batch(c, genomes)) batch.push_back({batch.size(), std::move(g)});
  std::vector<Result> results;
  const auto start = std::chrono::steady_clock::now();
  {
    py::gil_scoped_release free;
    LocalEvaluator evaluator(*c.space, c.config.fitness, BatchOptions{.threads = threads});
    results = evaluator.evaluate(batch);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> fitness, distance, body_length, thread_s;
  std::vector<std::uint8_t> valid;
  std::vector<std::int64_t> steps;
  py::list cause;
  for (const Result& r : results) {
    const Fitness& f = r.fitness;
    fitness.push_back(f.valid ? f.value : nan), distance.push_back(f.valid ? f.distance : nan);
    body_length.push_back(f.body_length), valid.push_back(f.valid), cause.append(f.cause);
    steps.push_back(static_cast<std::int64_t>(r.cost.steps)), thread_s.push_back(r.cost.thread_s);
  }
  const auto n = static_cast<py::ssize_t>(results.size());
  py::dict out;
  out["fitness"] = take_array(std::move(fitness), {n});
  out["valid"] = take_array(std::move(valid), {n}).attr("astype")("bool");
  out["cause"] = cause;
  out["distance"] = take_array(std::move(distance), {n});
  out["body_length"] = take_array(std::move(body_length), {n});
  out["steps"] = take_array(std::move(steps), {n});
  out["thread_s"] = take_array(std::move(thread_s), {n});
  out["wall_s"] = wall;
  return out;
}

std::optional<std::size_t> genome_length(const ConfigObject& c) {
  if (const auto* g = std::get_if<GaitGenome>(&c.sample)) return 3 * g->k.size() + 1;
  return std::nullopt;
}

std::vector<std::string> robust_names(const ConfigObject& c) {
  std::vector<std::string> names;
  for (Perturbation p : c.config.fitness.robust) names.emplace_back(name_of(p));
  return names;
}

const char* const kGenomeFormDoc =
    "A genome: for a gait, a float64 vector of genome_length = 3 n_springs + 1 numbers: k of every "
    "spring [N/m], then b [-], then c [rad], then omega [rad/s]; for the other kinds, a dict of numpy arrays "
    "named as the genome's fields (materials: k, b, c, cell_material, omega; morphology direct: k, b, c, cells, "
    "omega; spheres: k, b, c, x, y, z, radius, material, omega; cppn: k, b, c, node_id, node_activation, "
    "link_innovation, link_from, link_to, link_weight, link_enabled, omega), k, b, c being the material table's "
    "columns and omega a float.";

const char* const kEvaluateDoc = R"(evaluate(genomes, *, threads=0) -> dict

Evaluates a batch of genomes as `springbok evolve`'s workers do: each decoded,
settled for `settle` s (breathing ramping in), then measured for `duration` s,
under every perturbation of the config's robust fitness, the figure made by its
robust rule: the same figure, bit for bit, as evolve records for the genome,
whatever `threads` (OpenMP threads; 0: OpenMP's default). The GIL is released.
genomes: a list of genomes, or for a gait an (n, genome_length) array. A genome
that is not valid is refused (ValueError naming it); one whose simulation
diverges is invalid, never a fitness. Returns a dict:
  fitness      (n,) the figure selection ranks [fitness_unit: m or body lengths], NaN where invalid
  valid        (n,) bool
  cause        list of why each is invalid ("" when valid)
  distance     (n,) net horizontal distance of the centre of mass over the measured time [m], NaN where invalid
  body_length  (n,) the undeformed body's larger horizontal extent [m]
  steps        (n,) time steps, both phases and every perturbed copy
  thread_s     (n,) thread-seconds each cost [s]
  wall_s       the call's wall time [s])";

}  // namespace

void bind_genomes(py::module_& m) {
  py::class_<ConfigObject> config(m, "Config",
                                  "A run config (docs/EVOLUTION.md) and its genome space: random genomes, decoding "
                                  "and evaluation with the run's fitness. From springbok.load_config or Run.config.");
  m.def("load_config", &load, py::arg("path"),
        "Reads a run config TOML file (its body.scene relative to the file's folder). Raises OSError "
        "(FileNotFoundError, ...) when it cannot be opened and ValueError (\"file:line:column: key: problem\") "
        "when it is not a valid config.");
  config.def_property_readonly("source", [](const ConfigObject& c) { return c.source; }, "the config file");
  config.def_property_readonly("kind", [](const ConfigObject& c) { return kind_name(c.config.genome); },
                               "the genome kind: gait, materials, morphology (direct), (spheres) or (cppn)");
  config.def_property_readonly("genome_length", &genome_length,
                               "a gait genome's length, 3 n_springs + 1; None for the kinds whose genome is a dict");
  config.def_property_readonly("seed", [](const ConfigObject& c) { return c.config.run.seed; });
  config.def_property_readonly("islands", [](const ConfigObject& c) { return c.config.run.islands; });
  config.def_property_readonly("population", [](const ConfigObject& c) { return c.config.run.population; },
                               "members per island");
  config.def_property_readonly("generations", [](const ConfigObject& c) { return c.config.run.generations; },
                               "after generation 0");
  config.def_property_readonly("settle", [](const ConfigObject& c) { return c.config.fitness.settle; },
                               "simulated before measuring, breathing ramping in [s]");
  config.def_property_readonly("duration", [](const ConfigObject& c) { return c.config.fitness.duration; },
                               "the measured time [s]");
  config.def_property_readonly("fitness_unit", [](const ConfigObject& c) { return fitness_unit(c.config.fitness); },
                               "\"m\" or \"body lengths\"");
  config.def_property_readonly("robust", &robust_names, "the robust fitness's perturbations (dt/2, spring_noise, ...)");
  config.def_property_readonly("robust_rule",
                               [](const ConfigObject& c) { return std::string(name_in(kRobustRuleNames, c.config.fitness.robust_rule)); },
                               "how a robust fitness makes one figure: least or symmetric");
  config.def("random_genomes", &random_genomes, py::arg("n"), py::kw_only(), py::arg("seed") = py::none(),
             py::arg("island") = 0,
             (std::string("random_genomes(n, *, seed=None, island=0): the first n random genomes of island `island`'s "
                          "generation 0 in a run of `seed` (None: the config's), as evolve draws them. A gait's are an "
                          "(n, genome_length) float64 array, the other kinds' a list of dicts. ") + kGenomeFormDoc).c_str());
  config.def("check", [](const ConfigObject& c, py::handle genome) { checked_genome(c, genome, "genome"); },
             py::arg("genome"),
             (std::string("Raises ValueError naming the first problem of a genome that is not one of this config's "
                          "space (a wrong shape, dtype or key, a NaN, a gene out of its range); returns None. ") +
              kGenomeFormDoc).c_str());
  config.def("decode", &decode, py::arg("genome"),
             "The genome's robot as a springbok.Scene running its evaluation in one go: settle + duration s, "
             "breathing ramping in over the settle time (what evolve --champion-scene writes for a champion). "
             "Raises ValueError for a genome that is not valid.");
  config.def("evaluate", &evaluate, py::arg("genomes"), py::kw_only(), py::arg("threads") = 0, kEvaluateDoc);
  config.def("__repr__", [](const ConfigObject& c) {
    return "<springbok.Config " + c.source + ": " + kind_name(c.config.genome) + ", " +
           std::to_string(c.config.run.islands) + " islands x " + std::to_string(c.config.run.population) + ">";
  });
}

}  // namespace springbok::python
