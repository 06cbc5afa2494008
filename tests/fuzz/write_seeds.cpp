// Writes the binary seeds of the fuzz targets into corpus/<target>/: real
// messages, payloads, genomes, run files, run histories and migrant files of a
// toy run, written by the project's own writers. The text seeds (scenes,
// configs) are copies of files of the source tree. Run again after a format
// change: write_seeds CORPUS_FOLDER
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "../evolution/fixtures.hpp"
#include "../io/toy_run.hpp"
#include "body/genome_space.hpp"
#include "evolution/config_hash.hpp"
#include "evolution/serialize.hpp"
#include "genome_case.hpp"
#include "history_query.hpp"
#include "io/migrant_files.hpp"
#include "io/run_file.hpp"
#include "proto/codec.hpp"
#include "proto/messages.hpp"

using namespace springbok;
namespace fs = std::filesystem;

namespace {

fs::path corpus;

void seed(const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(corpus / target);
  std::ofstream(corpus / target / name, std::ios::binary) << bytes;
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---------------------------------------------------------------- compact histories

// Copies every attribute of `from` to `to`, whatever its type.
void copy_attributes(hid_t from, hid_t to) {
  H5Aiterate2(
      from, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t owner, const char* name, const H5A_info_t*, void* target) -> herr_t {
        const hid_t attribute = H5Aopen(owner, name, H5P_DEFAULT);
        const hid_t type = H5Aget_type(attribute), space = H5Aget_space(attribute);
        std::vector<char> buffer(H5Tget_size(type) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        H5Aread(attribute, type, buffer.data());
        const hid_t copy = H5Acreate2(*static_cast<hid_t*>(target), name, type, space, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(copy, type, buffer.data());
        if (H5Tis_variable_str(type) > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, buffer.data());
        H5Aclose(copy);
        H5Sclose(space);
        H5Tclose(type);
        H5Aclose(attribute);
        return 0;
      },
      &to);
}

// The run history at `from` again at `to`, each table stored contiguous, of
// the rows it holds, instead of in the writer's growing chunks of 128 to
// 65536 rows: the same history to a reader, a few tens of kilobytes instead
// of hundreds.
void compact_history(const fs::path& from, const fs::path& to) {
  const hid_t in = H5Fopen(from.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);   // the file format springbok writes (io/hdf5_helpers.hpp)
  H5Pset_libver_bounds(access, H5F_LIBVER_V18, H5F_LIBVER_V18);
  const hid_t out = H5Fcreate(to.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  copy_attributes(in, out);
  for (const char* name : {"history", "migrations", "evaluations"}) {
    const hid_t group = H5Gopen2(in, name, H5P_DEFAULT);
    hid_t copy = H5Gcreate2(out, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Literate(
        group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t owner, const char* table, const H5L_info_t*, void* target) -> herr_t {
          const hid_t dataset = H5Dopen2(owner, table, H5P_DEFAULT);
          const hid_t type = H5Dget_type(dataset), space = H5Dget_space(dataset);
          const int rank = H5Sget_simple_extent_ndims(space);
          hsize_t dims[2] = {0, 0};
          H5Sget_simple_extent_dims(space, dims, nullptr);
          std::vector<char> rows(H5Tget_size(type) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
          if (!rows.empty()) H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data());
          const hid_t new_space = H5Screate_simple(rank, dims, nullptr);
          const hid_t target_table = H5Dcreate2(*static_cast<hid_t*>(target), table, type, new_space, H5P_DEFAULT,
                                                H5P_DEFAULT, H5P_DEFAULT);
          if (!rows.empty()) H5Dwrite(target_table, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data());
          copy_attributes(dataset, target_table);
          H5Dclose(target_table);
          H5Sclose(new_space);
          H5Sclose(space);
          H5Tclose(type);
          H5Dclose(dataset);
          return 0;
        },
        &copy);
    H5Gclose(copy);
    H5Gclose(group);
  }
  H5Fclose(out);
  H5Fclose(in);
}

// ---------------------------------------------------------------- seeds

template <class T>
std::string message(const T& m) {
  const std::vector<char> bytes = proto::encode(m);
  return {bytes.begin(), bytes.end()};
}

// a toy run of two islands of three, for two generations after the first
test::RunRecorder toy_run(const fs::path& folder) {
  EvolutionConfig config = test::small_gait_config();
  config.run.population = 3;
  config.run.generations = 2;
  config.algorithm.tournament = 2;
  config.algorithm.elitism = 1;
  config.migration.every = 1;
  config.migration.migrants = 1;
  test::RunRecorder recorder;
  recorder.generation_seconds = 0.5;
  test::record_toy_run(recorder, config, (folder / "run.history.h5").string());
  recorder.record.champion_scene = "champion.toml";
  return recorder;
}

void messages(const test::RunRecorder& run) {
  const EvolutionConfig& config = run.record.config;
  const std::uint64_t hash = config_hash(config);
  seed("message", "setup", message(proto::Setup{hash, evaluation_config(config)}));
  seed("message", "ready", message(proto::Ready{hash, 2, "node-1", "avx2"}));
  proto::EvaluationRequest request{hash, 7, config.genome.kind, config.fitness, {}};
  for (const Individual& ind : run.record.archipelago.islands[0].population)
    request.candidates.push_back({ind.id, ind.genome});
  seed("message", "request", message(request));
  proto::EvaluationResult result{7, 1, 0.25, {}};
  proto::CandidateResult ok;
  ok.id = 3;
  ok.fitness.valid = true;
  ok.fitness.value = 0.5;
  ok.steps = 1000;
  proto::CandidateResult invalid;
  invalid.id = 4;
  invalid.status = proto::EvaluationStatus::invalid;
  invalid.cause = "diverged";
  result.results = {ok, invalid};
  seed("message", "result", message(result));
  seed("message", "stop", message(proto::Stop{"done"}));
  seed("message", "failure", message(proto::Failure{1, "cannot build the body"}));
  seed("message", "payload-checkpoint", "C" + proto::portable_bytes(config, run.record.archipelago));
  const auto& population = run.record.archipelago.islands[1].population;
  seed("message", "payload-migrants", "M" + proto::portable_bytes(population));
  seed("message", "payload-genome", "G" + proto::portable_bytes(population[0].genome));
}

void genomes() {
  const struct {
    const char* name;
    std::uint8_t space;
    std::array<std::uint8_t, 3> cells;
    std::uint8_t flags;
  } cases[] = {{"gait", 0, {1, 1, 1}, 0}, {"gait-omega", 0, {2, 1, 1}, 8},
               {"materials", 1, {2, 1, 1}, 1 | 4}, {"materials-fixed-table", 1, {1, 2, 1}, 3 | 8},
               {"direct", 2, {2, 2, 1}, 1 | 4}, {"direct-omega", 2, {3, 1, 2}, 2 | 4 | 8},
               {"spheres", 3, {2, 2, 2}, 1 | 4}, {"spheres-omega", 3, {3, 3, 1}, 3 | 8},
               {"cppn", 4, {3, 3, 3}, 1 | 4}, {"cppn-omega", 4, {2, 3, 2}, 3 | 8}};
  for (const auto& c : cases) {
    const std::string header = fuzz::genome_case_header(c.space, c.cells, c.flags);
    const EvolutionConfig config = fuzz::genome_case_config(reinterpret_cast<const std::uint8_t*>(header.data()));
    const auto space = make_genome_space(config.genome, config.body, config.physics);
    Rng rng({11, 0, 0, 0, Stream::initial});
    Genome genome = space->random(rng);
    // a cppn with hidden nodes and links between them, as evolution grows them
    if (c.space == 4)
      for (int step = 0; step < 12; ++step) space->mutate(genome, 0.3, rng);
    seed("genome", c.name, header + proto::portable_bytes(genome));
  }
}

void files(const test::RunRecorder& run, const fs::path& folder) {
  const fs::path run_file = folder / "run.h5";
  write_run_file(run_file.string(), run.record);
  seed("run_file", "run", file_bytes(run_file));
  RunRecord split = run.record;
  split.group = {1, 2};
  split.migrants = (folder / "migrants").string();
  split.migrants_wait = false;
  split.complete = true;
  write_run_file(run_file.string(), split);
  seed("run_file", "split-run", file_bytes(run_file));

  fuzz::HistoryQuery q;
  q.run_id = run.record.run_id;
  q.islands = islands_of(run.record);
  q.length = run.record.history;
  q.id = run.reports.back().evaluations.back().individual.id;
  const fs::path compact = folder / "compact.history.h5";
  compact_history(run.record.history_file, compact);
  const std::string history = file_bytes(compact);
  seed("run_history", "history", history + fuzz::query_bytes(q));
  q.length.generations = 1;
  q.length.migrations = run.reports[0].migrations.size();
  q.id = run.reports[0].evaluations[0].individual.id;
  seed("run_history", "history-first-generation", history + fuzz::query_bytes(q));

  const fs::path migrant_file = folder / "migrants.h5";
  const auto& population = run.record.archipelago.islands[0].population;
  write_migrant_file(migrant_file.string(), {run.record.run_id, 0, 1, 1, {population[0], population[1]}});
  seed("migrant_file", "two-migrants", file_bytes(migrant_file));
  write_migrant_file(migrant_file.string(), {run.record.run_id, 1, 2, 0, {}});
  seed("migrant_file", "no-migrants", file_bytes(migrant_file));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_seeds CORPUS_FOLDER\n";
    return 2;
  }
  corpus = argv[1];
  const fs::path folder = fs::temp_directory_path() / "springbok_write_seeds";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const test::RunRecorder run = toy_run(folder);
  messages(run);
  genomes();
  files(run, folder);
  fs::remove_all(folder);
  return 0;
}
