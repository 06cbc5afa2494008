// On-disk layout:
//   root attributes: format = "springbok-run", format_version = 8,
//     protocol_version, run_id (the config hash the run started with), config_hash,
//     config_source, config_text, genome_kind, algorithm (ga, hill_climber,
//     random_search), seed, generation (the last one done), evaluations, complete (0/1),
//     champion_scene (where the run writes its champion's scene, relative to the
//     file's folder; "" for none), hung_workers, hung_requests_copied (uint64:
//     workers reported silent and requests copied from them, over the run),
//     written (UTC, ISO 8601), and the
//     build that wrote it: springbok_version, _commit, _build_type, _compiler, _simd
//   group_index, group_count: a split run's job (0 and 1 for a whole run);
//     migrants: the folder of migrant files it shares with the others,
//     relative to this file's folder ("" for a whole run); migration:
//     "deterministic" or "asynchronous"
//   history_file: the run history's file name, in this file's folder;
//     history_generations, history_migrations, history_evaluations,
//     history_genome_bytes, history_cause_bytes (uint64): the rows of it this
//     checkpoint goes with
//   /history, /migrations, /evaluations: external links to those groups of
//     the history file (io/run_history.cpp has their layout); they may hold
//     rows of generations recorded after this checkpoint
//   /champion: attributes id, name, valid, fitness, distance, body_length, genome (JSON)
//   /checkpoint/state (B) uint8: the config and the archipelago in cereal's
//     portable binary archive; attribute fnv1a (uint64) of those bytes, so a
//     damaged checkpoint is named as such, not misread.
#include "io/run_file.hpp"

#include <filesystem>
#include <optional>
#include <vector>

#include "evolution/config_hash.hpp"
#include "evolution/serialize.hpp"
#include "io/checked_bytes.hpp"
#include "io/disk_sync.hpp"
#include "io/file_format.hpp"
#include "io/global_heap_check.hpp"
#include "io/hdf5_helpers.hpp"
#include "io/utc_time.hpp"
#include "proto/codec.hpp"

namespace springbok {

namespace {

using namespace h5;

constexpr const char* kFormat = kRunFormat;
constexpr std::int32_t kFormatVersion = 8;

Hid make_group(hid_t owner, const char* name, const std::string& path) {
  return checked(H5Gcreate2(owner, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path,
                 std::string("cannot create group ") + name);
}

// The run's history tables, where h5py users look for them: links into the history file.
void link_history(hid_t file, const RunRecord& r, const std::string& path) {
  const std::string name = std::filesystem::path(r.history_file).filename().string();
  write_string(file, "history_file", name, path);
  write_u64(file, "history_generations", r.history.generations, path);
  write_u64(file, "history_migrations", r.history.migrations, path);
  write_u64(file, "history_evaluations", r.history.evaluations, path);
  write_u64(file, "history_genome_bytes", r.history.genome_bytes, path);
  write_u64(file, "history_cause_bytes", r.history.cause_bytes, path);
  for (const char* group : {"history", "migrations", "evaluations"})
    check(H5Lcreate_external(name.c_str(), (std::string("/") + group).c_str(), file, group, H5P_DEFAULT, H5P_DEFAULT),
          path, std::string("cannot link ") + group);
}

void write_champion(hid_t file, const RunRecord& r, const std::string& path) {
  const Individual& c = r.archipelago.champion;
  Hid group = make_group(file, "champion", path);
  write_u64(group.get(), "id", c.id, path);
  write_string(group.get(), "name", id_name(c.id), path);
  write_int(group.get(), "valid", c.fitness.valid ? 1 : 0, path);
  write_double(group.get(), "fitness", c.fitness.value, path);
  write_double(group.get(), "distance", c.fitness.distance, path);
  write_double(group.get(), "body_length", c.fitness.body_length, path);
  write_string(group.get(), "genome", r.champion_genome, path);
}

void write_file(const std::string& file_path, const std::string& path, const RunRecord& r) {
  Hid file = create_file(file_path, path, kFormat, kFormatVersion);
  const hid_t root = file.get();
  write_int(root, "protocol_version", proto::kProtocolVersion, path);
  write_u64(root, "run_id", r.run_id, path);
  write_u64(root, "config_hash", config_hash(r.config), path);
  write_string(root, "config_source", r.config_source, path);
  write_string(root, "config_text", r.config_text, path);
  write_string(root, "genome_kind", std::string(name_of(r.config.genome.kind)), path);
  write_string(root, "algorithm", std::string(name_of(r.config.algorithm.name)), path);
  write_u64(root, "seed", r.config.run.seed, path);
  write_u64(root, "generation", r.archipelago.generation, path);
  write_u64(root, "evaluations", r.archipelago.evaluations, path);
  write_int(root, "complete", r.complete ? 1 : 0, path);
  write_u64(root, "hung_workers", r.hung_workers, path);
  write_u64(root, "hung_requests_copied", r.hung_requests_copied, path);
  write_string(root, "champion_scene", r.champion_scene, path);
  write_u64(root, "group_index", r.group.index, path);
  write_u64(root, "group_count", r.group.count, path);
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  write_string(root, "migrants",
               r.migrants.empty() ? "" : std::filesystem::absolute(r.migrants).lexically_relative(folder).string(), path);
  write_string(root, "migration", r.migrants_wait ? "deterministic" : "asynchronous", path);
  write_string(root, "written", utc_now_iso8601(), path);
  write_build_attributes(root, path);
  link_history(root, r, path);
  write_champion(root, r, path);

  Hid group = make_group(root, "checkpoint", path);
  write_checked_bytes(group.get(), "state", proto::portable_bytes(r.config, r.archipelago),
                      "cereal portable binary: config, archipelago state", path);
  if (!file.reset()) fail(path, "cannot close " + file_path);
}

// --- reading ---

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  H5Eclear2(H5E_DEFAULT);
  throw RunFileError("run file " + path + ": " + what);
}

bool has_attribute(hid_t owner, const char* name) { return H5Aexists(owner, name) > 0; }

std::string read_string(hid_t owner, const char* name, const std::string& path) {
  return required_text(owner, name, [&](const std::string& what) { refuse(path, what); });
}

template <class T>
T read_number(hid_t owner, const char* name, const std::string& path) {
  return required_number<T>(owner, name, [&](const std::string& what) { refuse(path, what); });
}

// Keeps `path` as `previous` (atomically replacing an older one): a hard link
// where the file system has them, else a copy.
void keep_as_previous(const std::string& path, const std::string& previous) {
  namespace fs = std::filesystem;
  const std::string staged = previous + ".tmp";
  std::error_code error;
  fs::remove(staged, error);
  fs::create_hard_link(path, staged, error);
  if (error) fs::copy_file(path, staged, fs::copy_options::overwrite_existing);
  fs::rename(staged, previous);
}

}  // namespace

std::string previous_run_file(const std::string& path) { return path + ".prev"; }

IslandRange islands_of(const RunRecord& record) {
  return islands_of(record.group, static_cast<std::uint32_t>(record.config.run.islands));
}

void write_run_file(const std::string& path, const RunRecord& record) {
  namespace fs = std::filesystem;
  replace_durably(
      path, [&](const std::string& temporary) { write_file(temporary, path, record); },
      [&] {
        try {
          if (fs::exists(path)) keep_as_previous(path, previous_run_file(path));
        } catch (const fs::filesystem_error& e) {
          throw std::runtime_error(path + ": cannot keep the previous checkpoint (" + e.code().message() + ")");
        }
      });
}

LatestRun read_latest_run_file(const std::string& path) {
  namespace fs = std::filesystem;
  try {
    return {read_run_file(path), ""};
  } catch (const ForeignRunFileError&) {
    throw;   // not damage: the previous checkpoint is no better, and the file stays as it is
  } catch (const RunFileError& latest) {
    const std::string previous = previous_run_file(path);
    if (!fs::exists(previous)) throw;
    LatestRun run;
    try {
      run.record = read_run_file(previous);
    } catch (const RunFileError&) {
      throw latest;
    }
    std::string kept = "it is gone";
    if (fs::exists(path)) {
      fs::rename(path, path + ".corrupt");
      kept = "kept as " + path + ".corrupt";
    }
    run.note = std::string(latest.what()) + "; " + kept + "; resuming from " + previous + " (generation " +
               std::to_string(run.record.archipelago.generation) + ")";
    return run;
  }
}

RunRecord read_run_file(const std::string& path) {
  if (!std::filesystem::exists(path)) refuse(path, "no such file");
  quiet_library();   // our messages, not HDF5's stack dump

  if (H5Fis_hdf5(path.c_str()) <= 0) refuse(path, "is not an HDF5 file");
  if (const std::string problem = global_heap_problem(path); !problem.empty()) refuse(path, problem);
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.get() < 0) refuse(path, "cannot be opened (" + hdf5_reason() + ")");
  if (!has_attribute(file.get(), "format")) refuse(path, "is not a springbok run file (no 'format' attribute)");
  const std::string format = read_string(file.get(), "format", path);
  if (format != kFormat)
    throw ForeignRunFileError("run file " + path + ": is not a springbok run file (its format is '" + format + "')");
  const auto version = read_number<std::int32_t>(file.get(), "format_version", path);
  if (version != kFormatVersion)
    throw ForeignRunFileError("run file " + path + ": is of run-file format version " + std::to_string(version) +
                              "; this build reads " + std::to_string(kFormatVersion) +
                              " (a run continues with the build that began it)");

  RunRecord r;
  r.config_source = read_string(file.get(), "config_source", path);
  r.config_text = read_string(file.get(), "config_text", path);
  r.complete = read_number<std::int32_t>(file.get(), "complete", path) != 0;
  r.hung_workers = read_number<std::uint64_t>(file.get(), "hung_workers", path);
  r.hung_requests_copied = read_number<std::uint64_t>(file.get(), "hung_requests_copied", path);
  if (has_attribute(file.get(), "champion_scene")) r.champion_scene = read_string(file.get(), "champion_scene", path);
  if (has_attribute(file.get(), "written")) r.written = read_string(file.get(), "written", path);
  if (has_attribute(file.get(), "springbok_version") && has_attribute(file.get(), "springbok_commit"))
    r.written_by = "springbok " + read_string(file.get(), "springbok_version", path) + " (" +
                   read_string(file.get(), "springbok_commit", path) + ")";

  const CheckedBytes state = read_checked_bytes(file.get(), "checkpoint/state");
  if (state.damaged) refuse(path, "the checkpoint is damaged: " + state.problem);
  if (!state.problem.empty()) refuse(path, state.problem);

  try {
    proto::read_portable_bytes(state.bytes, r.config, r.archipelago);
  } catch (const std::exception& e) {
    refuse(path, std::string("the checkpoint cannot be decoded: ") + e.what());
  }
  const auto hash = read_number<std::uint64_t>(file.get(), "config_hash", path);
  if (hash != config_hash(r.config))
    refuse(path, "the checkpoint's config does not match the file's config_hash");
  r.run_id = read_number<std::uint64_t>(file.get(), "run_id", path);
  r.group.index = static_cast<std::uint32_t>(read_number<std::uint64_t>(file.get(), "group_index", path));
  r.group.count = static_cast<std::uint32_t>(read_number<std::uint64_t>(file.get(), "group_count", path));
  if (const std::string problem = check_group(r.group, static_cast<std::uint32_t>(r.config.run.islands));
      !problem.empty())
    refuse(path, problem);
  const std::string migrants = read_string(file.get(), "migrants", path);
  if (!migrants.empty()) r.migrants = (std::filesystem::path(path).parent_path() / migrants).lexically_normal().string();
  const std::string migration = read_string(file.get(), "migration", path);
  if (migration != "deterministic" && migration != "asynchronous")
    refuse(path, "its migration is '" + migration + "' (deterministic or asynchronous)");
  r.migrants_wait = migration == "deterministic";
  // written as a bare file name in the run file's folder
  const std::string history = read_string(file.get(), "history_file", path);
  if (const std::filesystem::path name(history); name.empty() || name != name.filename() || name == "." || name == "..")
    refuse(path, "its history_file '" + history + "' is not the name of a file in its folder");
  r.history_file = (std::filesystem::path(path).parent_path() / history).string();
  r.history.generations = read_number<std::uint64_t>(file.get(), "history_generations", path);
  r.history.migrations = read_number<std::uint64_t>(file.get(), "history_migrations", path);
  r.history.evaluations = read_number<std::uint64_t>(file.get(), "history_evaluations", path);
  r.history.genome_bytes = read_number<std::uint64_t>(file.get(), "history_genome_bytes", path);
  r.history.cause_bytes = read_number<std::uint64_t>(file.get(), "history_cause_bytes", path);
  return r;
}

Checkpoint read_checkpoint(const RunRecord& record) {
  Checkpoint checkpoint{record.archipelago,
                        read_history(record.history_file, record.run_id, islands_of(record), record.history)};
  if (checkpoint.history.empty() || checkpoint.history.back().generation != record.archipelago.generation)
    throw RunFileError("run history " + record.history_file + ": its " + std::to_string(checkpoint.history.size()) +
                       " generations do not end at the checkpoint's generation " +
                       std::to_string(record.archipelago.generation));
  return checkpoint;
}

}  // namespace springbok
