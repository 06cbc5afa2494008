#include "evolution/config_hash.hpp"

#include "evolution/serialize.hpp"
#include "proto/codec.hpp"

namespace springbok {

std::uint64_t config_hash(const EvolutionConfig& config) { return proto::fnv1a(proto::portable_bytes(config)); }

}  // namespace springbok
