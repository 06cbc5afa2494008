// On-disk layout (G generations, I islands, M migrations, E evaluations, B
// bytes of genomes), every table growing along its rows:
//   root attributes: format = "springbok-run-history", format_version = 1,
//     run_id (of the run it belongs to: io/run_file.hpp), islands (I),
//     first_island (of a split run's group: its columns are islands
//     first_island .. first_island + I - 1; 0 for a whole run)
//   /history/generation (G) int32, evaluations_total (G) uint64, invalid_total (G) uint64,
//     champion_id (G) uint64, champion_fitness (G), record_s (G): the seconds
//     recording the generation before took (its rows and checkpoint), NaN for
//     the first generation of a process
//   /history/best, mean, diversity (G, I); evaluations, invalid, best_id (G, I) uint64;
//     mean is NaN for an island with no valid member, an invalid best is -inf
//   /migrations/generation, from, to (M) uint32, id, replaced (M) uint64, fitness (M)
//   /evaluations/id (E) uint64, generation, island (E) uint32, parents (E, 2) uint64
//     (2^64 - 1: none), age (E) uint32, valid (E) uint8, fitness, distance,
//     body_length (E), worker (E) uint32 (the rank; 0: the master's own
//     process), thread_s (E), steps (E) uint64,
//     genome_offset (E) uint64, genome_size (E) uint32: the individual's genome
//     in /evaluations/genomes (B) uint8, cereal's portable binary archive;
//     cause_offset (E) uint64, cause_size (E) uint32: why it is invalid, UTF-8
//     in /evaluations/causes (C) uint8 (size 0 when valid)
#include "io/run_history.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <limits>
#include <thread>
#include <span>
#include <string_view>

#include "io/disk_sync.hpp"
#include "io/file_format.hpp"
#include "io/global_heap_check.hpp"
#include "io/hdf5_tables.hpp"
#include "io/run_file_error.hpp"
#include "proto/codec.hpp"
#include "evolution/serialize.hpp"

namespace springbok {

namespace {

using namespace h5;

constexpr const char* kFormat = kRunHistoryFormat;
constexpr std::int32_t kFormatVersion = 1;

struct TableSpec {
  const char* name;
  hid_t (*type)();      // its HDF5 type in the file
  hsize_t columns;      // 0: one value per row; kPerIsland: one per island
  const char* units;    // "fit": the run's fitness unit
};
constexpr hsize_t kPerIsland = ~hsize_t{0};

constexpr auto f64 = file_type<double>, u64 = file_type<std::uint64_t>, u32 = file_type<std::uint32_t>,
               u8 = file_type<std::uint8_t>, i32 = file_type<std::int32_t>;

const TableSpec kHistory[] = {
    {"generation", i32, 0, "1"},        {"evaluations_total", u64, 0, "1"},
    {"invalid_total", u64, 0, "1"},     {"champion_id", u64, 0, "id"},
    {"champion_fitness", f64, 0, "fit"}, {"record_s", f64, 0, "s"},
    {"best", f64, kPerIsland, "fit"},
    {"mean", f64, kPerIsland, "fit"},   {"diversity", f64, kPerIsland, "1"},
    {"evaluations", u64, kPerIsland, "1"}, {"invalid", u64, kPerIsland, "1"},
    {"best_id", u64, kPerIsland, "id"}};
const TableSpec kMigrations[] = {{"generation", u32, 0, "1"}, {"from", u32, 0, "island"},
                                 {"to", u32, 0, "island"},    {"id", u64, 0, "id"},
                                 {"replaced", u64, 0, "id"},  {"fitness", f64, 0, "fit"}};
const TableSpec kEvaluations[] = {
    {"id", u64, 0, "id"},           {"generation", u32, 0, "1"},   {"island", u32, 0, "island"},
    {"parents", u64, 2, "id"},      {"age", u32, 0, "generations"}, {"valid", u8, 0, "1"},
    {"fitness", f64, 0, "fit"},     {"distance", f64, 0, "m"},     {"body_length", f64, 0, "m"},
    {"worker", u32, 0, "rank"},     {"thread_s", f64, 0, "s"},     {"steps", u64, 0, "1"},
    {"genome_offset", u64, 0, "byte"}, {"genome_size", u32, 0, "byte"},
    {"cause_offset", u64, 0, "byte"},  {"cause_size", u32, 0, "byte"}};

// The evaluations' texts of any length, in the evaluations group: a table of
// bytes that the offset and size columns index (variable-length HDF5 strings
// would cost a heap of several KiB at each append).
struct ByteTable {
  TableSpec spec;
  std::uint64_t HistoryLength::*rows;
};
const ByteTable kByteTables[] = {{{"genomes", u8, 0, "byte"}, &HistoryLength::genome_bytes},
                                 {{"causes", u8, 0, "UTF-8"}, &HistoryLength::cause_bytes}};

struct Group {
  const char* name;
  std::span<const TableSpec> tables;
  std::uint64_t HistoryLength::*rows;
  hsize_t chunk_rows;
};
const Group kGroups[] = {{"history", kHistory, &HistoryLength::generations, 128},
                         {"migrations", kMigrations, &HistoryLength::migrations, 128},
                         {"evaluations", kEvaluations, &HistoryLength::evaluations, 1024}};
constexpr hsize_t kByteChunk = 1 << 16;

void create_spec(hid_t group, const TableSpec& t, std::uint32_t islands, hsize_t chunk, const char* fitness_units,
                 const std::string& path) {
  const hsize_t columns = t.columns == kPerIsland ? islands : t.columns;
  const char* units = std::string(t.units) == "fit" ? fitness_units : t.units;
  create_table(group, t.name, t.type(), columns, chunk, units, path);
}

void create_tables(hid_t file, std::uint32_t islands, const char* fitness_units, const std::string& path) {
  for (const Group& g : kGroups) {
    Hid group = checked(H5Gcreate2(file, g.name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path,
                        std::string("cannot create group ") + g.name);
    for (const TableSpec& t : g.tables) create_spec(group.get(), t, islands, g.chunk_rows, fitness_units, path);
    if (g.rows == &HistoryLength::evaluations)
      for (const ByteTable& b : kByteTables) create_spec(group.get(), b.spec, islands, kByteChunk, "", path);
  }
}

// Calls visit(group, table name, rows the length gives it) for every table.
template <class Visit>
void for_each_table(hid_t file, const HistoryLength& length, const std::string& path, Visit&& visit) {
  for (const Group& g : kGroups) {
    Hid group = checked(H5Gopen2(file, g.name, H5P_DEFAULT), H5Gclose, path, std::string("has no group ") + g.name);
    for (const TableSpec& t : g.tables) visit(group.get(), g.name, t.name, length.*g.rows);
    if (g.rows == &HistoryLength::evaluations)
      for (const ByteTable& b : kByteTables) visit(group.get(), g.name, b.spec.name, length.*b.rows);
  }
}

// Whether another process holds `path` with an flock() that an opening with
// `flags` would meet.
bool held_the_other_way(const std::string& path, unsigned flags) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = flock(fd, (flags == H5F_ACC_RDONLY ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);   // releases the probe's flock, if it took one
  return held;
}

Hid open_history(const std::string& path, unsigned flags, bool reading = true) {
  if (!std::filesystem::exists(path)) throw RunFileError("run history " + path + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw RunFileError("run history " + path + ": is not an HDF5 file");
  // an append opens the file its writer checked when it began
  if (reading)
    if (const std::string problem = global_heap_problem(path); !problem.empty())
      throw RunFileError("run history " + path + ": " + problem);
  // HDF5 flock()s what it opens, shared to read and exclusive to write, and
  // fails at once on a file another process holds the other way: a run's
  // append and a reader of it (`springbok inspect`) meet so, each holding the
  // file for the moment it reads or appends. Each waits the other out
  // (before, an inspect could end the run it read); a holder that keeps it
  // open (a Python session) is still an error, after kWaitSteps. A failed
  // flock says so itself (EWOULDBLOCK): a holder that let go between it and
  // the probe would otherwise pass for a file that cannot be opened at all.
  constexpr int kWaitSteps = 3000;   // of 10 ms
  const std::string lock_failed = std::strerror(EWOULDBLOCK);
  for (int step = 0;; ++step) {
    Hid file(H5Fopen(path.c_str(), flags, H5P_DEFAULT), H5Fclose);
    if (file.get() >= 0) return file;
    const std::string reason = hdf5_reason();
    const bool locked = reason.find(lock_failed) != std::string::npos || held_the_other_way(path, flags);
    if (step == kWaitSteps || !locked)
      throw RunFileError("run history " + path + ": cannot be opened (" + reason + ")");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// Refuses a file that is not the history of the run `run_id`.
void check_identity(hid_t file, std::uint64_t run_id, const std::string& path) {
  if (read_text_attribute(file, "format") != kFormat)
    throw RunFileError("run history " + path + ": is not a springbok run history");
  const auto version = read_number_attribute<std::int32_t>(file, "format_version");
  const auto id = read_number_attribute<std::uint64_t>(file, "run_id");
  if (!version || !id) throw RunFileError("run history " + path + ": has no format_version or run_id");
  if (*version != kFormatVersion)
    throw RunFileError("run history " + path + ": is of format version " + std::to_string(*version) +
                       "; this build reads " + std::to_string(kFormatVersion));
  if (*id != run_id)
    throw RunFileError("run history " + path + ": belongs to another run (run id " + std::to_string(*id) +
                       ", this run's " + std::to_string(run_id) + ")");
}

// Refuses a history shorter than `length` in any table.
void check_length(hid_t file, const HistoryLength& length, const std::string& path) {
  for_each_table(file, length, path, [&](hid_t group, const char* group_name, const char* name, std::uint64_t need) {
    const hsize_t have = table_rows(group, name, path);
    if (have < need)
      throw RunFileError("run history " + path + ": " + group_name + "/" + name + " has " + std::to_string(have) +
                         " rows; the checkpoint needs " + std::to_string(need));
  });
}

Fitness stored_fitness(double value) {
  Fitness f;
  f.valid = value > -std::numeric_limits<double>::infinity();
  f.value = value;
  return f;
}

}  // namespace

std::string history_file_of(const std::string& run_file) {
  std::filesystem::path p(run_file);
  if (p.extension() == ".h5") p.replace_extension();
  return p.string() + ".history.h5";
}

HistoryWriter HistoryWriter::create(std::string path, std::uint64_t run_id, IslandRange range,
                                    const char* fitness_units) {
  const std::uint32_t islands = range.size();
  RunLock lock = RunLock::take(path);   // before the truncation below
  quiet_library();
  // the library's oldest format that holds these tables: the newer ones mark
  // a file open for writing in it, and a writer killed mid-append would leave
  // it marked, refused by every later opening
  Hid file = create_file(path, path, kFormat, kFormatVersion);
  write_u64(file.get(), "run_id", run_id, path);
  write_attribute(file.get(), "islands", file_type<std::uint32_t>(), memory_type<std::uint32_t>(), {}, &islands, path);
  write_attribute(file.get(), "first_island", file_type<std::uint32_t>(), memory_type<std::uint32_t>(), {},
                  &range.first, path);
  create_tables(file.get(), islands, fitness_units, path);
  if (!file.reset()) fail(path, "cannot close the run history");
  sync_to_disk(path, path);
  return HistoryWriter(std::move(path), std::move(lock), range, {});
}

HistoryWriter HistoryWriter::reopen(std::string path, std::uint64_t run_id, IslandRange islands,
                                    HistoryLength keep) {
  RunLock lock = RunLock::take(path);
  quiet_library();
  Hid file = open_history(path, H5F_ACC_RDWR);
  check_identity(file.get(), run_id, path);
  check_length(file.get(), keep, path);
  for_each_table(file.get(), keep, path,
                 [&](hid_t group, const char*, const char* name, std::uint64_t rows) { cut_rows(group, name, rows, path); });
  if (!file.reset()) fail(path, "cannot close the run history");
  sync_to_disk(path, path);
  return HistoryWriter(std::move(path), std::move(lock), islands, keep);
}

namespace {

void append_generation(hid_t file, const GenerationReport& r, double previous_record_s, IslandRange range,
                       const std::string& path) {
  Hid g = checked(H5Gopen2(file, "history", H5P_DEFAULT), H5Gclose, path, "has no group history");
  const std::uint32_t islands = range.size();
  if (r.islands.size() != islands) fail(path, "a generation of " + std::to_string(r.islands.size()) + " islands");
  std::vector<double> best, mean, diversity;
  std::vector<std::uint64_t> evaluations, invalid, best_id;
  for (const IslandStats& s : r.islands) {
    best.push_back(s.best.value);
    mean.push_back(s.mean.value_or(std::numeric_limits<double>::quiet_NaN()));
    diversity.push_back(s.diversity);
    evaluations.push_back(s.evaluations);
    invalid.push_back(s.invalid);
    best_id.push_back(s.best_id);
  }
  const auto one = [&](const char* name, auto value) { append_rows(g.get(), name, std::vector{value}, 0, path); };
  one("generation", static_cast<std::int32_t>(r.generation));
  one("evaluations_total", r.evaluations_total);
  one("invalid_total", r.invalid_total);
  one("champion_id", r.champion_id);
  one("champion_fitness", r.champion.value);
  one("record_s", previous_record_s);
  append_rows(g.get(), "best", best, islands, path);
  append_rows(g.get(), "mean", mean, islands, path);
  append_rows(g.get(), "diversity", diversity, islands, path);
  append_rows(g.get(), "evaluations", evaluations, islands, path);
  append_rows(g.get(), "invalid", invalid, islands, path);
  append_rows(g.get(), "best_id", best_id, islands, path);
}

void append_migrations(hid_t file, const std::vector<MigrationRecord>& migrations, const std::string& path) {
  Hid g = checked(H5Gopen2(file, "migrations", H5P_DEFAULT), H5Gclose, path, "has no group migrations");
  std::vector<std::uint32_t> generation, from, to;
  std::vector<std::uint64_t> id, replaced;
  std::vector<double> fitness;
  for (const MigrationRecord& m : migrations) {
    generation.push_back(m.generation), from.push_back(m.from), to.push_back(m.to);
    id.push_back(m.id), replaced.push_back(m.replaced), fitness.push_back(m.fitness.value);
  }
  append_rows(g.get(), "generation", generation, 0, path);
  append_rows(g.get(), "from", from, 0, path);
  append_rows(g.get(), "to", to, 0, path);
  append_rows(g.get(), "id", id, 0, path);
  append_rows(g.get(), "replaced", replaced, 0, path);
  append_rows(g.get(), "fitness", fitness, 0, path);
}

// Appends the evaluations, their genomes and causes after the `length` bytes already there.
void append_evaluations(hid_t file, const std::vector<EvaluationRecord>& records, HistoryLength& length,
                        const std::string& path) {
  Hid g = checked(H5Gopen2(file, "evaluations", H5P_DEFAULT), H5Gclose, path, "has no group evaluations");
  std::vector<std::uint64_t> id, parents, steps, genome_offset, cause_offset;
  std::vector<std::uint32_t> generation, island, age, worker, genome_size, cause_size;
  std::vector<std::uint8_t> valid, genomes, causes;
  std::vector<double> fitness, distance, body_length, thread_s;
  // a text appended to `bytes`, indexed by `offset` and `size`
  const auto ragged = [](const std::string& text, std::vector<std::uint8_t>& bytes, std::uint64_t& end,
                         std::vector<std::uint64_t>& offset, std::vector<std::uint32_t>& size) {
    offset.push_back(end), size.push_back(static_cast<std::uint32_t>(text.size()));
    bytes.insert(bytes.end(), text.begin(), text.end());
    end += text.size();
  };
  for (const EvaluationRecord& e : records) {
    const Individual& ind = e.individual;
    const IdParts parts = split_id(ind.id);
    id.push_back(ind.id), generation.push_back(parts.generation), island.push_back(parts.island);
    parents.push_back(ind.parents.size() > 0 ? ind.parents[0] : kNoParent);
    parents.push_back(ind.parents.size() > 1 ? ind.parents[1] : kNoParent);
    age.push_back(ind.age), valid.push_back(ind.fitness.valid ? 1 : 0);
    fitness.push_back(ind.fitness.value), distance.push_back(ind.fitness.distance);
    body_length.push_back(ind.fitness.body_length);
    worker.push_back(e.worker), thread_s.push_back(e.cost.thread_s), steps.push_back(e.cost.steps);
    ragged(proto::portable_bytes(ind.genome), genomes, length.genome_bytes, genome_offset, genome_size);
    ragged(ind.fitness.cause, causes, length.cause_bytes, cause_offset, cause_size);
  }
  append_rows(g.get(), "id", id, 0, path);
  append_rows(g.get(), "generation", generation, 0, path);
  append_rows(g.get(), "island", island, 0, path);
  append_rows(g.get(), "parents", parents, 2, path);
  append_rows(g.get(), "age", age, 0, path);
  append_rows(g.get(), "valid", valid, 0, path);
  append_rows(g.get(), "fitness", fitness, 0, path);
  append_rows(g.get(), "distance", distance, 0, path);
  append_rows(g.get(), "body_length", body_length, 0, path);
  append_rows(g.get(), "worker", worker, 0, path);
  append_rows(g.get(), "thread_s", thread_s, 0, path);
  append_rows(g.get(), "steps", steps, 0, path);
  append_rows(g.get(), "genome_offset", genome_offset, 0, path);
  append_rows(g.get(), "genome_size", genome_size, 0, path);
  append_rows(g.get(), "cause_offset", cause_offset, 0, path);
  append_rows(g.get(), "cause_size", cause_size, 0, path);
  append_rows(g.get(), "genomes", genomes, 0, path);
  append_rows(g.get(), "causes", causes, 0, path);
  length.evaluations += records.size();
}

}  // namespace

void HistoryWriter::append(const GenerationReport& r, double previous_record_s) {
  quiet_library();
  Hid file = open_history(path_, H5F_ACC_RDWR, false);
  HistoryLength after = length_;
  append_generation(file.get(), r, previous_record_s, islands_, path_);
  append_migrations(file.get(), r.migrations, path_);
  append_evaluations(file.get(), r.evaluations, after, path_);
  if (!file.reset()) fail(path_, "cannot close the run history");
  sync_to_disk(path_, path_);
  after.generations += 1;
  after.migrations += r.migrations.size();
  length_ = after;
}

namespace {

// Runs read(file) on the history at `path` once it is known to be the run
// `run_id`'s and to hold `length`; every failure is a RunFileError naming the file.
template <class Read>
auto read_checked(const std::string& path, std::uint64_t run_id, const HistoryLength& length, Read&& read) {
  quiet_library();
  try {
    Hid file = open_history(path, H5F_ACC_RDONLY);
    check_identity(file.get(), run_id, path);
    check_length(file.get(), length, path);
    return read(file.get());
  } catch (const RunFileError&) {
    throw;
  } catch (const std::exception& e) {
    throw RunFileError(std::string("run history ") + e.what());
  }
}

std::vector<GenerationReport> read_generations(hid_t file, hsize_t G, IslandRange range, const std::string& path) {
  const hsize_t I = range.size();
  Hid h = checked(H5Gopen2(file, "history", H5P_DEFAULT), H5Gclose, path, "has no group history");
  const auto column = [&]<class T>(const char* name, T, hsize_t columns) {
    return read_rows<T>(h.get(), name, 0, G, columns, path);
  };
  const auto generation = column("generation", std::int32_t{}, 0);
  const auto evaluations_total = column("evaluations_total", std::uint64_t{}, 0);
  const auto invalid_total = column("invalid_total", std::uint64_t{}, 0);
  const auto champion_id = column("champion_id", std::uint64_t{}, 0);
  const auto champion_fitness = column("champion_fitness", 0.0, 0);
  const auto best = column("best", 0.0, I), mean = column("mean", 0.0, I), diversity = column("diversity", 0.0, I);
  const auto evaluations = column("evaluations", std::uint64_t{}, I), invalid = column("invalid", std::uint64_t{}, I);
  const auto best_id = column("best_id", std::uint64_t{}, I);
  std::vector<GenerationReport> reports(G);
  for (hsize_t g = 0; g < G; ++g) {
    GenerationReport& r = reports[g];
    r.generation = static_cast<std::uint32_t>(generation[g]);
    r.evaluations_total = evaluations_total[g], r.invalid_total = invalid_total[g];
    r.champion_id = champion_id[g], r.champion = stored_fitness(champion_fitness[g]);
    for (hsize_t i = 0; i < I; ++i) {
      const hsize_t k = g * I + i;
      IslandStats s;
      s.island = range.first + static_cast<std::uint32_t>(i), s.best_id = best_id[k], s.best = stored_fitness(best[k]);
      if (!std::isnan(mean[k])) s.mean = mean[k];
      s.diversity = diversity[k], s.evaluations = evaluations[k], s.invalid = invalid[k];
      r.islands.push_back(s);
    }
  }
  return reports;
}

// Files the first M migrations under the reports of their generations.
void read_migrations(hid_t file, hsize_t M, std::vector<GenerationReport>& reports, const std::string& path) {
  Hid m = checked(H5Gopen2(file, "migrations", H5P_DEFAULT), H5Gclose, path, "has no group migrations");
  const auto column = [&]<class T>(const char* name, T) { return read_rows<T>(m.get(), name, 0, M, 0, path); };
  const auto generation = column("generation", std::uint32_t{}), from = column("from", std::uint32_t{}),
             to = column("to", std::uint32_t{});
  const auto id = column("id", std::uint64_t{}), replaced = column("replaced", std::uint64_t{});
  const auto fitness = column("fitness", 0.0);
  for (hsize_t k = 0; k < M; ++k) {
    if (generation[k] >= reports.size() || reports[generation[k]].generation != generation[k])
      throw RunFileError("run history " + path + ": migration " + std::to_string(k) + " is of generation " +
                         std::to_string(generation[k]) + ", not one of the history's");
    reports[generation[k]].migrations.push_back(
        {generation[k], from[k], to[k], id[k], stored_fitness(fitness[k]), replaced[k]});
  }
}

// Refuses a text [offset, offset + size) lying past the `bytes` bytes of the
// byte table `name` the checkpoint goes with, so that a damaged size is not
// allocated or read.
void check_text_span(const char* name, std::uint64_t offset, std::uint32_t size, std::uint64_t bytes,
                     const char* what, IndividualId id, const std::string& path) {
  if (size > bytes || offset > bytes - size)
    throw RunFileError("run history " + path + ": the " + what + " of " + id_name(id) + " (" + std::to_string(size) +
                       " bytes at " + std::to_string(offset) + ") lies past the " + std::to_string(bytes) +
                       " bytes of " + name + " the checkpoint goes with");
}

// The bytes [offset, offset + size) of the byte table `name` of `g`.
std::vector<std::uint8_t> read_text(hid_t g, const char* name, std::uint64_t offset, std::uint32_t size,
                                    std::uint64_t bytes, const char* what, IndividualId id, const std::string& path) {
  check_text_span(name, offset, size, bytes, what, id, path);
  return read_rows<std::uint8_t>(g, name, offset, size, 0, path);
}

Genome decode_genome(std::string_view bytes, IndividualId id, const std::string& path) {
  Genome genome;
  try {
    proto::read_portable_bytes(bytes, genome);
  } catch (const std::exception& error) {
    throw RunFileError("run history " + path + ": the genome of " + id_name(id) + " does not decode (" +
                       error.what() + ")");
  }
  return genome;
}

// The evaluation in row `row` of the evaluations group `g`, its genome decoded.
EvaluationRecord read_evaluation(hid_t g, hsize_t row, const HistoryLength& length, const std::string& path) {
  const auto value = [&]<class T>(const char* name, T) { return read_rows<T>(g, name, row, 1, 0, path)[0]; };
  EvaluationRecord e;
  Individual& ind = e.individual;
  ind.id = value("id", std::uint64_t{});
  for (IndividualId p : read_rows<std::uint64_t>(g, "parents", row, 1, 2, path))
    if (p != kNoParent) ind.parents.push_back(p);
  ind.age = value("age", std::uint32_t{});
  ind.fitness.valid = value("valid", std::uint8_t{}) != 0;
  ind.fitness.value = value("fitness", 0.0);
  ind.fitness.distance = value("distance", 0.0);
  ind.fitness.body_length = value("body_length", 0.0);
  const auto cause = read_text(g, "causes", value("cause_offset", std::uint64_t{}), value("cause_size", std::uint32_t{}),
                               length.cause_bytes, "cause", ind.id, path);
  ind.fitness.cause.assign(cause.begin(), cause.end());
  e.worker = value("worker", std::uint32_t{});
  e.cost.thread_s = value("thread_s", 0.0);
  e.cost.steps = value("steps", std::uint64_t{});
  const auto bytes = read_text(g, "genomes", value("genome_offset", std::uint64_t{}),
                               value("genome_size", std::uint32_t{}), length.genome_bytes, "genome", ind.id, path);
  ind.genome = decode_genome(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), ind.id, path);
  return e;
}

// Every text of the byte table `name` (`bytes` long) that the offset and size
// columns `offsets` and `sizes` of the first `rows` rows index.
std::vector<std::string> read_texts(hid_t g, const char* name, const char* offsets, const char* sizes, hsize_t rows,
                                    std::uint64_t bytes, const char* what, const std::vector<IndividualId>& id,
                                    const std::string& path) {
  const auto offset = read_rows<std::uint64_t>(g, offsets, 0, rows, 0, path);
  const auto size = read_rows<std::uint32_t>(g, sizes, 0, rows, 0, path);
  for (hsize_t r = 0; r < rows; ++r) check_text_span(name, offset[r], size[r], bytes, what, id[r], path);
  const auto all = read_rows<std::uint8_t>(g, name, 0, bytes, 0, path);
  std::vector<std::string> texts(rows);
  for (hsize_t r = 0; r < rows; ++r)
    texts[r].assign(reinterpret_cast<const char*>(all.data()) + offset[r], size[r]);
  return texts;
}

EvaluationColumns read_evaluation_columns(hid_t g, const HistoryLength& length, const std::string& path) {
  const hsize_t E = length.evaluations;
  const auto column = [&]<class T>(const char* name, T, hsize_t columns = 0) {
    return read_rows<T>(g, name, 0, E, columns, path);
  };
  EvaluationColumns c;
  c.id = column("id", std::uint64_t{});
  c.parents = column("parents", std::uint64_t{}, 2);
  c.generation = column("generation", std::uint32_t{}), c.island = column("island", std::uint32_t{});
  c.age = column("age", std::uint32_t{});
  c.valid = column("valid", std::uint8_t{});
  c.fitness = column("fitness", 0.0), c.distance = column("distance", 0.0);
  c.body_length = column("body_length", 0.0);
  c.worker = column("worker", std::uint32_t{});
  c.thread_s = column("thread_s", 0.0);
  c.steps = column("steps", std::uint64_t{});
  c.cause = read_texts(g, "causes", "cause_offset", "cause_size", E, length.cause_bytes, "cause", c.id, path);
  const std::vector<std::string> genomes =
      read_texts(g, "genomes", "genome_offset", "genome_size", E, length.genome_bytes, "genome", c.id, path);
  c.genome.reserve(E);
  for (hsize_t r = 0; r < E; ++r) c.genome.push_back(decode_genome(genomes[r], c.id[r], path));
  return c;
}

}  // namespace

std::vector<GenerationReport> read_history(const std::string& path, std::uint64_t run_id, IslandRange islands,
                                           const HistoryLength& length) {
  return read_checked(path, run_id, length, [&](hid_t file) {
    std::vector<GenerationReport> reports = read_generations(file, length.generations, islands, path);
    read_migrations(file, length.migrations, reports, path);
    return reports;
  });
}

double last_record_s(const std::string& path, std::uint64_t run_id, const HistoryLength& length) {
  return read_checked(path, run_id, length, [&](hid_t file) {
    Hid h = checked(H5Gopen2(file, "history", H5P_DEFAULT), H5Gclose, path, "has no group history");
    // each row holds the time of the generation before it
    if (length.generations == 0) return std::numeric_limits<double>::quiet_NaN();
    return read_rows<double>(h.get(), "record_s", length.generations - 1, 1, 0, path)[0];
  });
}

std::optional<EvaluationRecord> find_evaluation(const std::string& path, std::uint64_t run_id, IndividualId id,
                                                const HistoryLength& length) {
  return read_checked(path, run_id, length, [&](hid_t file) -> std::optional<EvaluationRecord> {
    Hid g = checked(H5Gopen2(file, "evaluations", H5P_DEFAULT), H5Gclose, path, "has no group evaluations");
    const auto ids = read_rows<std::uint64_t>(g.get(), "id", 0, length.evaluations, 0, path);
    const auto found = std::find(ids.begin(), ids.end(), id);
    if (found == ids.end()) return std::nullopt;
    return read_evaluation(g.get(), static_cast<hsize_t>(found - ids.begin()), length, path);
  });
}

EvaluationColumns read_evaluations(const std::string& path, std::uint64_t run_id, const HistoryLength& length) {
  return read_checked(path, run_id, length, [&](hid_t file) {
    Hid g = checked(H5Gopen2(file, "evaluations", H5P_DEFAULT), H5Gclose, path, "has no group evaluations");
    return read_evaluation_columns(g.get(), length, path);
  });
}

}  // namespace springbok
