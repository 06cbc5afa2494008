// springbok.open_run and springbok.Run: run files (evolve --out) read back as
// `springbok inspect` reads them (run/run_reading.hpp), a split run's files as
// the one run they make, with the evaluations table as a numpy structured
// array (io/run_history.hpp) and the champion as a genome and a scene. A run
// is read as of its last checkpoint when opened; reading takes no lock and
// writes nothing, so a run being written goes on undisturbed.
#include <cerrno>
#include <filesystem>
#include <limits>
#include <utility>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/scene.hpp"
#include "io/run_history.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/config_object.hpp"
#include "python/errors.hpp"
#include "python/genome_values.hpp"
#include "run/champion_scene.hpp"
#include "run/run_reading.hpp"

namespace springbok::python {

namespace {

struct RunObject {
  StoredRun run;
  ConfigObject config;
  py::object document;      // inspect --json's, as a dict
  py::object evaluations;   // read on first use: None until then
  py::list genomes;         // in the evaluations' row order, with them
};

std::vector<std::string> paths_of(py::handle paths) {
  const py::module_ os = py::module_::import("os");
  std::vector<std::string> out;
  if (py::isinstance<py::str>(paths) || py::hasattr(paths, "__fspath__"))
    out.push_back(py::str(os.attr("fspath")(paths)));
  else
    for (py::handle p : py::iter(paths)) out.push_back(py::str(os.attr("fspath")(p)));
  if (out.empty()) throw std::invalid_argument("paths: no run file given");
  // missing is Python's FileNotFoundError; a file that is there but not a
  // run's is springbok.RunFileError (read_run_file's)
  for (const std::string& path : out)
    if (std::error_code unknown; !std::filesystem::exists(path, unknown))
      throw FileError(path + ": no such run file", ENOENT);
  return out;
}

RunObject open_run(py::handle paths) {
  const std::vector<std::string> files = paths_of(paths);
  std::vector<StoredRun> runs = read_runs(files);
  if (runs.size() != 1)
    throw std::invalid_argument("paths: the files hold " + std::to_string(runs.size()) +
                                " runs, not one (give one run's file, or every job's file of one split run)");
  RunObject r{std::move(runs[0]), {}, py::none(), py::none(), py::list()};
  const RunRecord& first = r.run.records[0];
  r.config = make_config_object(first.config, first.config_source);
  const std::string text = inspect_json(r.run).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  r.document = py::module_::import("json").attr("loads")(text);
  return r;
}

// One file's evaluations as a structured array; an invalid one's fitness and
// distance are NaN, never a figure. Appends its genomes to `genomes`.
py::object evaluation_table(EvaluationColumns c, py::list& genomes) {
  const auto n = static_cast<py::ssize_t>(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.valid[i]) continue;
    c.fitness[i] = c.distance[i] = std::numeric_limits<double>::quiet_NaN();
  }
  const py::module_ np = py::module_::import("numpy");
  static const std::pair<const char*, const char*> kColumns[] = {
      {"id", "u8"},       {"generation", "u4"}, {"island", "u4"},      {"parents", "(2,)u8"}, {"age", "u4"},
      {"valid", "?"},     {"fitness", "f8"},    {"distance", "f8"},    {"body_length", "f8"}, {"cause", "O"},
      {"worker", "u4"},   {"thread_s", "f8"},   {"steps", "u8"}};
  py::list fields;
  for (const auto& [name, type] : kColumns) fields.append(py::make_tuple(name, type));
  const py::object dtype = np.attr("dtype")(fields);
  py::object table = np.attr("empty")(n, dtype);
  table["id"] = take_array(std::move(c.id), {n});
  table["generation"] = take_array(std::move(c.generation), {n});
  table["island"] = take_array(std::move(c.island), {n});
  table["parents"] = take_array(std::move(c.parents), {n, 2});
  table["age"] = take_array(std::move(c.age), {n});
  table["valid"] = take_array(std::move(c.valid), {n});
  table["fitness"] = take_array(std::move(c.fitness), {n});
  table["distance"] = take_array(std::move(c.distance), {n});
  table["body_length"] = take_array(std::move(c.body_length), {n});
  py::list cause;
  for (const std::string& text : c.cause) {   // UTF-8 as written; a damaged byte is replaced, not thrown
    PyObject* decoded = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
    if (!decoded) throw py::error_already_set();
    cause.append(py::reinterpret_steal<py::str>(decoded));
  }
  table["cause"] = np.attr("array")(cause, py::arg("dtype") = "O");
  table["worker"] = take_array(std::move(c.worker), {n});
  table["thread_s"] = take_array(std::move(c.thread_s), {n});
  table["steps"] = take_array(std::move(c.steps), {n});
  for (const Genome& g : c.genome) genomes.append(genome_to_python(g));
  return table;
}

// Every file's table, a split run's in the order one job would have written
// them: generation by generation, each in id order.
void read_evaluations_once(RunObject& r) {
  if (!r.evaluations.is_none()) return;
  py::list tables, genomes;
  for (const RunRecord& record : r.run.records)
    tables.append(evaluation_table(read_evaluations(record.history_file, record.run_id, record.history), genomes));
  if (tables.size() == 1) {
    r.evaluations = tables[0], r.genomes = genomes;
    return;
  }
  const py::module_ np = py::module_::import("numpy");
  const py::object all = np.attr("concatenate")(tables);
  const py::object order = np.attr("lexsort")(py::make_tuple(all["id"], all["generation"]));
  r.evaluations = all[order];
  r.genomes = py::list();
  for (py::handle i : order) r.genomes.append(genomes[i]);
}

py::dict champion(const RunObject& r) {
  const Individual& best = r.run.result.champion;
  py::dict out;
  out["id"] = best.id;
  out["name"] = id_name(best.id);
  out["parents"] = best.parents;
  out["valid"] = best.fitness.valid;
  out["fitness"] = best.fitness.valid ? py::object(py::float_(best.fitness.value)) : py::none();
  out["distance"] = best.fitness.valid ? py::object(py::float_(best.fitness.distance)) : py::none();
  out["body_length"] = best.fitness.body_length;
  out["cause"] = best.fitness.cause;
  out["genome"] = genome_to_python(best.genome);
  return out;
}

Scene champion_scene(const RunObject& r) {
  const RunRecord& first = r.run.records[0];
  return parse_scene(champion_scene_text(first.config, *r.config.space, r.run.result.champion),
                     "<champion of " + r.run.files[0] + ">");
}

const char* const kEvaluationsDoc =
    "Every evaluation the run made up to its last checkpoint, as a numpy structured array, one row each in "
    "the order made (generation by generation, each in id order; a split run's files merged so): "
    "id (uint64: island << 48 | generation << 24 | index), generation, island, parents (2 ids, "
    "2**64 - 1 where none), age [generations], valid (bool), fitness [fitness_unit] and distance [m] (NaN where "
    "invalid), body_length [m], cause (str, \"\" when valid), worker (the MPI rank that simulated it, 0: the "
    "master's process), thread_s (thread-seconds it cost [s]; the file keeps no wall time per evaluation), "
    "steps (time steps, both phases, every perturbed copy). Read on first use and kept.";

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<RunObject> run(m, "Run",
                            "A run read from its run file (evolve --out), or from every job's file of a split run "
                            "(evolve --group), as of its last checkpoint. From springbok.open_run.");
  m.def("open_run", &open_run, py::arg("paths"),
        "open_run(paths) -> Run: a run file, or a list of the run files of one run's jobs (evolve --group), read "
        "as `springbok inspect` reads them, also while the run is being written (nothing is locked or written). "
        "Raises FileNotFoundError for a missing file, springbok.RunFileError (an OSError) for one that is not a "
        "run file, of another format version or damaged, and ValueError for files that do not make one run.");
  run.def_property_readonly("files", [](const RunObject& r) { return r.run.files; }, "its run files, in group order");
  run.def_property_readonly("document", [](const RunObject& r) { return r.document; },
                            "what `springbok inspect --json` prints for it, as a dict");
  run.def_property_readonly("complete", [](const RunObject& r) { return r.run.complete; },
                            "whether it reached its last generation");
  run.def_property_readonly("generations_done", [](const RunObject& r) { return r.run.result.history.back().generation; });
  run.def_property_readonly("config", [](const RunObject& r) { return r.config; },
                            "its config as run (command-line overrides applied), a springbok.Config");
  run.def_property_readonly("evaluations", [](RunObject& r) { read_evaluations_once(r); return r.evaluations; },
                            kEvaluationsDoc);
  run.def("genomes", [](RunObject& r) { read_evaluations_once(r); return r.genomes; },
          "Every evaluation's genome, in the evaluations' row order (springbok.Config's forms: a vector for a "
          "gait, a dict for the other kinds).");
  run.def_property_readonly("champion", &champion,
                            "the best individual evaluated: id, name, parents, valid, fitness [fitness_unit], "
                            "distance [m], body_length [m], cause, genome");
  run.def("champion_scene", &champion_scene,
          "The champion as a springbok.Scene: the text evolve --champion-scene writes, settle + measured phases "
          "in one run.");
  run.def("__repr__", [](const RunObject& r) {
    return "<springbok.Run " + r.run.files[0] + (r.run.files.size() > 1 ? " (+ " + std::to_string(r.run.files.size() - 1) + " jobs)" : std::string()) +
           ": generation " + std::to_string(r.run.result.history.back().generation) + " of " +
           std::to_string(r.run.records[0].config.run.generations) + (r.run.complete ? ", complete>" : ">");
  });
}

}  // namespace springbok::python
