// The migrants between the jobs of a split run (evolution/migrant_exchange.hpp),
// as files in a folder every job reads and writes: one small HDF5 file per
// sending island, migration generation and receiving job, written whole or
// not at all (a temporary file, flushed, renamed into place), read by that
// job when it needs it, and removed by it once no checkpoint it could resume
// from comes before that generation.
//
// Layout of FOLDER/i<from>.g<generation>.to<group>.migrants.h5:
//   root attributes: format "springbok-migrants", format_version 1, run_id
//     (of the run it belongs to: io/run_file.hpp), from, generation,
//     to_group, count
//   /individuals (B) uint8: the emigrants, best first, in cereal's portable
//     binary archive; attribute fnv1a of those bytes
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "evolution/individual.hpp"
#include "evolution/migrant_exchange.hpp"

namespace springbok {

// A file that is not a migrant file, is damaged, or belongs to another run or
// another island or generation than its name says: the message names it.
class MigrantFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MigrantFile {
  std::uint64_t run_id = 0;
  std::uint32_t from = 0, generation = 0, to_group = 0;
  std::vector<Individual> migrants;
};

// "i<from>.g<generation>.to<to_group>.migrants.h5"
std::string migrant_file_name(std::uint32_t from, std::uint32_t generation, std::uint32_t to_group);

void write_migrant_file(const std::string& path, const MigrantFile& file);
MigrantFile read_migrant_file(const std::string& path);

// A MigrantExchange over a folder, for the job of group `group`. `waits`:
// deterministic (a job waits for the migrants it is owed) or asynchronous.
// `on_wait` hears, about once a minute while the job waits, which file it
// waits for.
class MigrantFolder final : public MigrantExchange {
 public:
  MigrantFolder(std::string folder, std::uint64_t run_id, std::uint32_t group, bool waits,
                std::function<void(const std::string& waiting_for)> on_wait = {});

  void post(std::uint32_t from, std::uint32_t generation, std::uint32_t to_group,
            const std::vector<Individual>& emigrants) override;
  // Throws MigrantFileError for a file there that is not this run's, or not what its name says.
  std::optional<std::vector<Individual>> fetch(std::uint32_t from, std::uint32_t generation) override;
  bool waits() const override { return waits_; }
  void idle() override;

  // Removes the files for this job of generations up to `generation`: once
  // every checkpoint it could resume from is at or past it, it never reads
  // them again. Returns how many it removed.
  std::size_t forget_through(std::uint32_t generation);

 private:
  std::string path_of(std::uint32_t from, std::uint32_t generation, std::uint32_t to_group) const;

  std::string folder_;
  std::uint64_t run_id_;
  std::uint32_t group_;
  bool waits_;
  std::function<void(const std::string&)> on_wait_;
  std::string waiting_for_;                          // the last file fetched and not there
  std::chrono::milliseconds pause_{1};               // grows while nothing comes
  std::chrono::steady_clock::time_point last_said_{};
};

}  // namespace springbok
