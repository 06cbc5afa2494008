#include "io/migrant_files.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "io/checked_bytes.hpp"
#include "io/disk_sync.hpp"
#include "io/file_format.hpp"
#include "io/hdf5_helpers.hpp"
#include "proto/codec.hpp"
#include "evolution/serialize.hpp"

namespace springbok {

using namespace h5;

namespace {

constexpr const char* kFormat = kMigrantsFormat;
constexpr std::int32_t kFormatVersion = 1;

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  H5Eclear2(H5E_DEFAULT);
  throw MigrantFileError("migrant file " + path + ": " + what);
}

void write_file(const std::string& file_path, const std::string& path, const MigrantFile& m) {
  Hid file = create_file(file_path, path, kFormat, kFormatVersion);
  const hid_t root = file.get();
  write_u64(root, "run_id", m.run_id, path);
  write_u64(root, "from", m.from, path);
  write_u64(root, "generation", m.generation, path);
  write_u64(root, "to_group", m.to_group, path);
  write_u64(root, "count", m.migrants.size(), path);
  write_build_attributes(root, path);
  write_checked_bytes(root, "individuals", proto::portable_bytes(m.migrants),
                      "cereal portable binary: the emigrants, best first", path);
  if (!file.reset()) throw std::runtime_error(path + ": cannot close " + file_path);
}

}  // namespace

std::string migrant_file_name(std::uint32_t from, std::uint32_t generation, std::uint32_t to_group) {
  return "i" + std::to_string(from) + ".g" + std::to_string(generation) + ".to" + std::to_string(to_group) +
         ".migrants.h5";
}

void write_migrant_file(const std::string& path, const MigrantFile& file) {
  replace_durably(path, [&](const std::string& temporary) { write_file(temporary, path, file); });
}

MigrantFile read_migrant_file(const std::string& path) {
  quiet_library();
  if (H5Fis_hdf5(path.c_str()) <= 0) refuse(path, "is not an HDF5 file (cut short, or another file)");
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.get() < 0) refuse(path, "cannot be opened (" + hdf5_reason() + ")");
  const auto no = [&](const std::string& what) { refuse(path, what); };
  const std::optional<std::string> format = read_text_attribute(file.get(), "format");
  if (format != kFormat) refuse(path, "is not a springbok migrant file");
  const auto version = required_number<std::int32_t>(file.get(), "format_version", no);
  if (version != kFormatVersion)
    refuse(path, "is of migrant-file format version " + std::to_string(version) + "; this build reads " +
                     std::to_string(kFormatVersion));
  MigrantFile m;
  m.run_id = required_number<std::uint64_t>(file.get(), "run_id", no);
  m.from = static_cast<std::uint32_t>(required_number<std::uint64_t>(file.get(), "from", no));
  m.generation = static_cast<std::uint32_t>(required_number<std::uint64_t>(file.get(), "generation", no));
  m.to_group = static_cast<std::uint32_t>(required_number<std::uint64_t>(file.get(), "to_group", no));
  const auto count = required_number<std::uint64_t>(file.get(), "count", no);
  const CheckedBytes bytes = read_checked_bytes(file.get(), "individuals");
  if (bytes.damaged) refuse(path, "is damaged: " + bytes.problem);
  if (!bytes.problem.empty()) refuse(path, bytes.problem);
  try {
    proto::read_portable_bytes(bytes.bytes, m.migrants);
  } catch (const std::exception& e) {
    refuse(path, std::string("its individuals cannot be decoded: ") + e.what());
  }
  if (m.migrants.size() != count)
    refuse(path, "holds " + std::to_string(m.migrants.size()) + " individuals, its count says " + std::to_string(count));
  return m;
}

MigrantFolder::MigrantFolder(std::string folder, std::uint64_t run_id, std::uint32_t group, bool waits,
                             std::function<void(const std::string&)> on_wait)
    : folder_(std::move(folder)), run_id_(run_id), group_(group), waits_(waits), on_wait_(std::move(on_wait)) {
  std::filesystem::create_directories(folder_);
}

std::string MigrantFolder::path_of(std::uint32_t from, std::uint32_t generation, std::uint32_t to_group) const {
  return (std::filesystem::path(folder_) / migrant_file_name(from, generation, to_group)).string();
}

void MigrantFolder::post(std::uint32_t from, std::uint32_t generation, std::uint32_t to_group,
                         const std::vector<Individual>& emigrants) {
  write_migrant_file(path_of(from, generation, to_group), {run_id_, from, generation, to_group, emigrants});
}

std::optional<std::vector<Individual>> MigrantFolder::fetch(std::uint32_t from, std::uint32_t generation) {
  const std::string path = path_of(from, generation, group_);
  if (!std::filesystem::exists(path)) {
    waiting_for_ = path;
    return std::nullopt;
  }
  MigrantFile m = read_migrant_file(path);
  if (m.run_id != run_id_)
    throw MigrantFileError("migrant file " + path + " is of another run (run id " + std::to_string(m.run_id) +
                           "; this run's is " + std::to_string(run_id_) + "): move it out of " + folder_);
  if (m.from != from || m.generation != generation || m.to_group != group_)
    throw MigrantFileError("migrant file " + path + " holds the emigrants of island " + std::to_string(m.from) +
                           " at generation " + std::to_string(m.generation) + " for group " +
                           std::to_string(m.to_group) + ", not what its name says");
  pause_ = std::chrono::milliseconds(1);
  return std::move(m.migrants);
}

std::size_t MigrantFolder::forget_through(std::uint32_t generation) {
  namespace fs = std::filesystem;
  const std::string suffix = ".to" + std::to_string(group_) + ".migrants.h5";
  std::size_t removed = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder_)) {
    const std::string name = entry.path().filename().string();
    unsigned from = 0, at = 0;
    int used = 0;
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0 ||
        std::sscanf(name.c_str(), "i%u.g%u%n", &from, &at, &used) != 2 ||
        name.substr(static_cast<std::size_t>(used)) != suffix || at > generation)
      continue;
    std::error_code ignored;   // another process may have removed it
    if (fs::remove(entry.path(), ignored)) ++removed;
  }
  return removed;
}

void MigrantFolder::idle() {
  const auto now = std::chrono::steady_clock::now();
  if (on_wait_ && now - last_said_ >= std::chrono::minutes(1)) {
    on_wait_(waiting_for_);
    last_said_ = now;
  }
  std::this_thread::sleep_for(pause_);
  pause_ = std::min<std::chrono::milliseconds>(2 * pause_, std::chrono::milliseconds(200));
}

}  // namespace springbok
