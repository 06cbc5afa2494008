// A run split over several jobs, each a master with its own workers evolving
// one group of the islands; the emigrants an island sends to an island of
// another job travel through a MigrantExchange (io/migrant_files.hpp: small
// files in a shared folder). Deterministic by default: a job waits for the
// migrants it is owed, so the run is, island by island, the run one job
// makes. Asynchronous: a job takes what has come and never waits, and the
// run then depends on the jobs' timing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evolution/individual.hpp"

namespace springbok {

// Group `index` of `count`: the islands one job evolves.
struct IslandGroup {
  std::uint32_t index = 0;
  std::uint32_t count = 1;
};

// Islands [first, end): contiguous, the groups' sizes differing by at most one.
struct IslandRange {
  std::uint32_t first = 0, end = 0;
  bool contains(std::uint32_t island) const { return island >= first && island < end; }
  std::uint32_t size() const { return end - first; }
};

IslandRange islands_of(IslandGroup group, std::uint32_t islands);

// The group of `count` that evolves `island`.
std::uint32_t group_of(std::uint32_t island, std::uint32_t count, std::uint32_t islands);

// What is wrong with a group for a run of `islands` islands; "" when nothing.
std::string check_group(IslandGroup group, std::uint32_t islands);

class MigrantExchange {
 public:
  virtual ~MigrantExchange() = default;
  // The emigrants of island `from` (of this job) at `generation`, for the
  // job of group `to_group`, which evolves one or more of their destinations.
  virtual void post(std::uint32_t from, std::uint32_t generation, std::uint32_t to_group,
                    const std::vector<Individual>& emigrants) = 0;
  // The emigrants of island `from` (of another job) at `generation`, for
  // this job; nullopt while they have not come.
  virtual std::optional<std::vector<Individual>> fetch(std::uint32_t from, std::uint32_t generation) = 0;
  // True: a job waits for the migrants it is owed; false: it takes what has come.
  virtual bool waits() const = 0;
  // The job has nothing to do but wait for migrants: returns after a while.
  virtual void idle() = 0;
};

}  // namespace springbok
