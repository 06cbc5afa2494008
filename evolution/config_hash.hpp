// The run's id: FNV-1a of its config's portable encoding (evolution/serialize.hpp),
// the same for the same config on every rank and machine. The run file keeps it,
// and every message to a worker names its run by it.
#pragma once

#include <cstdint>

#include "evolution/config.hpp"

namespace springbok {

std::uint64_t config_hash(const EvolutionConfig& config);

}  // namespace springbok
