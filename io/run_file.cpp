// On-disk layout (G generations, I islands, M migrations):
//   root attributes: format = "springbok-run", format_version = 1,
//     protocol_version, config_hash, config_source, config_text, genome_kind,
//     seed, generation (the last one done), evaluations, complete (0/1),
//     champion_scene (where the run writes its champion's scene, relative to the
//     file's folder; "" for none), written (UTC, ISO 8601), and the
//     build that wrote it: springbok_version, _commit, _build_type, _compiler, _simd
//   /history/generation (G) int32, evaluations_total (G) uint64, invalid_total (G) uint64,
//     champion_id (G) uint64, champion_fitness (G)
//   /history/best, mean, diversity (G, I); evaluations, invalid, best_id (G, I) uint64;
//     mean is NaN for an island with no valid member, an invalid best is -inf
//   /migrations/generation, from, to (M) uint32, id, replaced (M) uint64, fitness (M)
//   /champion: attributes id, name, valid, fitness, distance, body_length, genome (JSON)
//   /checkpoint/state (B) uint8: the config and the archipelago with its whole
//     history in cereal's portable binary archive; attribute fnv1a (uint64) of
//     those bytes, so a damaged checkpoint is named as such, not misread.
#include "io/run_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include <cereal/archives/portable_binary.hpp>

#include "io/hdf5_helpers.hpp"
#include "proto/codec.hpp"
#include "proto/serialize_types.hpp"

namespace springbok {

namespace {

using namespace h5;

constexpr const char* kFormat = "springbok-run";
constexpr std::int32_t kFormatVersion = 1;

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

void write_u64(hid_t owner, const char* name, std::uint64_t value, const std::string& path) {
  write_attribute(owner, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, {}, &value, path);
}

template <class T>
void write_column(hid_t group, const char* name, const std::vector<T>& values, std::size_t columns,
                  const char* units, const std::string& path) {
  hid_t file_type, memory_type;
  if constexpr (std::is_same_v<T, double>) {
    file_type = H5T_IEEE_F64LE, memory_type = H5T_NATIVE_DOUBLE;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    file_type = H5T_STD_U64LE, memory_type = H5T_NATIVE_UINT64;
  } else if constexpr (std::is_same_v<T, std::uint32_t>) {
    file_type = H5T_STD_U32LE, memory_type = H5T_NATIVE_UINT32;
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    file_type = H5T_STD_U8LE, memory_type = H5T_NATIVE_UINT8;
  } else {
    static_assert(std::is_same_v<T, std::int32_t>);
    file_type = H5T_STD_I32LE, memory_type = H5T_NATIVE_INT32;
  }
  std::vector<hsize_t> dims{values.size() / (columns ? columns : 1)};
  if (columns) dims.push_back(columns);
  write_dataset(group, name, file_type, memory_type, dims, values.data(), units, path);
}

Hid make_group(hid_t owner, const char* name, const std::string& path) {
  return checked(H5Gcreate2(owner, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path,
                 std::string("cannot create group ") + name);
}

const char* fitness_units(const EvolutionConfig& c) { return c.fitness.per_body_length ? "body lengths" : "m"; }

void write_history(hid_t file, const RunRecord& r, const std::string& path) {
  const auto& history = r.checkpoint.history;
  const std::size_t islands = static_cast<std::size_t>(r.config.run.islands);
  std::vector<std::int32_t> generation;
  std::vector<std::uint64_t> evaluations_total, invalid_total, champion_id, evaluations, invalid, best_id;
  std::vector<double> champion_fitness, best, mean, diversity;
  for (const GenerationReport& g : history) {
    generation.push_back(static_cast<std::int32_t>(g.generation));
    evaluations_total.push_back(g.evaluations_total);
    invalid_total.push_back(g.invalid_total);
    champion_id.push_back(g.champion.id);
    champion_fitness.push_back(g.champion.fitness.value);
    for (std::size_t i = 0; i < islands; ++i) {
      const IslandStats& s = g.islands.at(i);
      best.push_back(s.best.value);
      mean.push_back(s.mean.value_or(std::numeric_limits<double>::quiet_NaN()));
      diversity.push_back(s.diversity);
      evaluations.push_back(s.evaluations);
      invalid.push_back(s.invalid);
      best_id.push_back(s.best_id);
    }
  }
  const char* units = fitness_units(r.config);
  Hid group = make_group(file, "history", path);
  write_column(group.get(), "generation", generation, 0, "1", path);
  write_column(group.get(), "evaluations_total", evaluations_total, 0, "1", path);
  write_column(group.get(), "invalid_total", invalid_total, 0, "1", path);
  write_column(group.get(), "champion_id", champion_id, 0, "id", path);
  write_column(group.get(), "champion_fitness", champion_fitness, 0, units, path);
  write_column(group.get(), "best", best, islands, units, path);
  write_column(group.get(), "mean", mean, islands, units, path);
  write_column(group.get(), "diversity", diversity, islands, "1", path);
  write_column(group.get(), "evaluations", evaluations, islands, "1", path);
  write_column(group.get(), "invalid", invalid, islands, "1", path);
  write_column(group.get(), "best_id", best_id, islands, "id", path);
}

void write_migrations(hid_t file, const RunRecord& r, const std::string& path) {
  std::vector<std::uint32_t> generation, from, to;
  std::vector<std::uint64_t> id, replaced;
  std::vector<double> fitness;
  for (const MigrationRecord& m : r.checkpoint.archipelago.migrations) {
    generation.push_back(m.generation);
    from.push_back(m.from);
    to.push_back(m.to);
    id.push_back(m.id);
    replaced.push_back(m.replaced);
    fitness.push_back(m.fitness.value);
  }
  Hid group = make_group(file, "migrations", path);
  write_column(group.get(), "generation", generation, 0, "1", path);
  write_column(group.get(), "from", from, 0, "island", path);
  write_column(group.get(), "to", to, 0, "island", path);
  write_column(group.get(), "id", id, 0, "id", path);
  write_column(group.get(), "replaced", replaced, 0, "id", path);
  write_column(group.get(), "fitness", fitness, 0, fitness_units(r.config), path);
}

void write_champion(hid_t file, const RunRecord& r, const std::string& path) {
  const Individual& c = r.checkpoint.archipelago.champion;
  Hid group = make_group(file, "champion", path);
  write_u64(group.get(), "id", c.id, path);
  write_string(group.get(), "name", id_name(c.id), path);
  write_int(group.get(), "valid", c.fitness.valid ? 1 : 0, path);
  write_double(group.get(), "fitness", c.fitness.value, path);
  write_double(group.get(), "distance", c.fitness.distance, path);
  write_double(group.get(), "body_length", c.fitness.body_length, path);
  write_string(group.get(), "genome", r.champion_genome, path);
}

std::string encode_state(const RunRecord& r) {
  std::ostringstream out(std::ios::binary);
  {
    cereal::PortableBinaryOutputArchive archive(out);
    archive(r.config, r.checkpoint.archipelago, r.checkpoint.history);
  }
  return std::move(out).str();
}

void write_file(const std::string& file_path, const std::string& path, const RunRecord& r) {
  Hid file = checked(H5Fcreate(file_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, path,
                     "cannot create " + file_path);
  const hid_t root = file.get();
  write_string(root, "format", kFormat, path);
  write_int(root, "format_version", kFormatVersion, path);
  write_int(root, "protocol_version", proto::kProtocolVersion, path);
  write_u64(root, "config_hash", proto::config_hash(r.config), path);
  write_string(root, "config_source", r.config_source, path);
  write_string(root, "config_text", r.config_text, path);
  write_string(root, "genome_kind",
               r.config.genome.kind == GenomeKind::gait        ? "gait"
               : r.config.genome.kind == GenomeKind::materials ? "materials"
                                                               : "morphology",
               path);
  write_u64(root, "seed", r.config.run.seed, path);
  write_u64(root, "generation", r.checkpoint.archipelago.generation, path);
  write_u64(root, "evaluations", r.checkpoint.archipelago.evaluations, path);
  write_int(root, "complete", r.complete ? 1 : 0, path);
  write_string(root, "champion_scene", r.champion_scene, path);
  write_string(root, "written", utc_now_iso8601(), path);
  write_build_attributes(root, path);
  write_history(root, r, path);
  write_migrations(root, r, path);
  write_champion(root, r, path);

  const std::string state = encode_state(r);
  Hid group = make_group(root, "checkpoint", path);
  const std::vector<std::uint8_t> bytes(state.begin(), state.end());
  write_column(group.get(), "state", bytes, 0, "bytes", path);
  Hid dataset = checked(H5Dopen2(group.get(), "state", H5P_DEFAULT), H5Dclose, path, "cannot reopen state");
  write_u64(dataset.get(), "fnv1a", proto::fnv1a(state), path);
  write_string(dataset.get(), "encoding", "cereal portable binary: config, archipelago state, history", path);
  if (!file.reset()) fail(path, "cannot close " + file_path);
}

// --- reading ---

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  H5Eclear2(H5E_DEFAULT);
  throw RunFileError("run file " + path + ": " + what);
}

bool has_attribute(hid_t owner, const char* name) { return H5Aexists(owner, name) > 0; }

std::string read_string(hid_t owner, const char* name, const std::string& path) {
  if (!has_attribute(owner, name)) refuse(path, std::string("has no '") + name + "' attribute");
  std::optional<std::string> value = read_text_attribute(owner, name);
  if (!value) refuse(path, std::string("attribute '") + name + "' is not a text");
  return *value;
}

template <class T>
T read_number(hid_t owner, const char* name, hid_t memory_type, const std::string& path) {
  if (!has_attribute(owner, name)) refuse(path, std::string("has no '") + name + "' attribute");
  Hid attribute(H5Aopen(owner, name, H5P_DEFAULT), H5Aclose);
  T value{};
  if (H5Aread(attribute.get(), memory_type, &value) < 0)
    refuse(path, std::string("attribute '") + name + "' is not a number");
  return value;
}

// Flushes a file, or a directory's entries, to the disk.
void sync_to_disk(const std::filesystem::path& path, const std::string& run_file) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  const int error = errno;
  if (fd >= 0) ::close(fd);
  if (!synced)
    throw std::runtime_error(run_file + ": cannot flush " + path.string() + " to the disk (" +
                             std::strerror(error) + ")");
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

void write_run_file(const std::string& path, const RunRecord& record) {
  namespace fs = std::filesystem;
  const std::string temporary = path + ".tmp";
  try {
    write_file(temporary, path, record);
    sync_to_disk(temporary, path);
    if (fs::exists(path)) keep_as_previous(path, previous_run_file(path));
  } catch (const fs::filesystem_error& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error(path + ": cannot keep the previous checkpoint (" + e.code().message() + ")");
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    const std::string reason = error.message();
    fs::remove(temporary, error);
    throw std::runtime_error(path + ": cannot rename " + temporary + " into place (" + reason + ")");
  }
  // the renames are durable once the folder's entries are
  sync_to_disk(fs::absolute(path).parent_path(), path);
}

LatestRun read_latest_run_file(const std::string& path) {
  namespace fs = std::filesystem;
  try {
    return {read_run_file(path), ""};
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
               std::to_string(run.record.checkpoint.archipelago.generation) + ")";
    return run;
  }
}

RunRecord read_run_file(const std::string& path) {
  if (!std::filesystem::exists(path)) refuse(path, "no such file");
  H5E_auto2_t handler;
  void* handler_data;
  H5Eget_auto2(H5E_DEFAULT, &handler, &handler_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);   // our messages, not HDF5's stack dump
  struct Restore {
    H5E_auto2_t handler;
    void* data;
    ~Restore() { H5Eset_auto2(H5E_DEFAULT, handler, data); }
  } restore{handler, handler_data};

  if (H5Fis_hdf5(path.c_str()) <= 0) refuse(path, "is not an HDF5 file");
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.get() < 0) refuse(path, "cannot be opened (" + hdf5_reason() + ")");
  if (!has_attribute(file.get(), "format")) refuse(path, "is not a springbok run file (no 'format' attribute)");
  const std::string format = read_string(file.get(), "format", path);
  if (format != kFormat) refuse(path, "is not a springbok run file (its format is '" + format + "')");
  const auto version = read_number<std::int32_t>(file.get(), "format_version", H5T_NATIVE_INT32, path);
  if (version != kFormatVersion)
    refuse(path, "is of run-file format version " + std::to_string(version) + "; this build reads " +
                     std::to_string(kFormatVersion));

  RunRecord r;
  r.config_source = read_string(file.get(), "config_source", path);
  r.config_text = read_string(file.get(), "config_text", path);
  r.complete = read_number<std::int32_t>(file.get(), "complete", H5T_NATIVE_INT32, path) != 0;
  if (has_attribute(file.get(), "champion_scene")) r.champion_scene = read_string(file.get(), "champion_scene", path);
  if (has_attribute(file.get(), "written")) r.written = read_string(file.get(), "written", path);
  if (has_attribute(file.get(), "springbok_version") && has_attribute(file.get(), "springbok_commit"))
    r.written_by = "springbok " + read_string(file.get(), "springbok_version", path) + " (" +
                   read_string(file.get(), "springbok_commit", path) + ")";

  Hid dataset(H5Dopen2(file.get(), "checkpoint/state", H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0) refuse(path, "has no checkpoint (/checkpoint/state)");
  Hid space(H5Dget_space(dataset.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) refuse(path, "checkpoint/state is unreadable");
  std::string state(static_cast<std::size_t>(n), '\0');
  if (n > 0 && H5Dread(dataset.get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, state.data()) < 0)
    refuse(path, "checkpoint/state is unreadable (" + hdf5_reason() + ")");
  const auto stored_hash = read_number<std::uint64_t>(dataset.get(), "fnv1a", H5T_NATIVE_UINT64, path);
  if (proto::fnv1a(state) != stored_hash) refuse(path, "the checkpoint is damaged: its bytes do not match their checksum");

  std::istringstream in(state, std::ios::binary);
  try {
    cereal::PortableBinaryInputArchive archive(in);
    archive(r.config, r.checkpoint.archipelago, r.checkpoint.history);
  } catch (const std::exception& e) {
    refuse(path, std::string("the checkpoint cannot be decoded: ") + e.what());
  }
  const auto hash = read_number<std::uint64_t>(file.get(), "config_hash", H5T_NATIVE_UINT64, path);
  if (hash != proto::config_hash(r.config))
    refuse(path, "the checkpoint's config does not match the file's config_hash");
  return r;
}

}  // namespace springbok
