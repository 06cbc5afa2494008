// The genome spaces' decoders (body/genome_space.hpp): any genome, in any
// space (genome_case.hpp), is refused by check() with its first problem, or is
// valid, and a valid one decodes to a model that validates and builds, its
// mutants and children valid too (genome_invariants.hpp).
#include <cstdint>
#include <string_view>

#include "body/genome_space.hpp"
#include "fuzz_support.hpp"
#include "genome_case.hpp"
#include "genome_invariants.hpp"
#include "proto/codec.hpp"
#include "proto/serialize_types.hpp"

using namespace springbok;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < fuzz::kGenomeHeaderBytes) return 0;
  const EvolutionConfig config = fuzz::genome_case_config(data);
  fuzz::require(!validate(config).has_value(), "every genome case is a valid config");
  const auto space = make_genome_space(config.genome, config.body, config.physics);

  Genome genome;
  try {
    proto::read_portable_bytes(
        std::string_view(reinterpret_cast<const char*>(data) + fuzz::kGenomeHeaderBytes, size - fuzz::kGenomeHeaderBytes),
        genome);
  } catch (const std::exception&) {
    return 0;
  }
  if (!space->check(genome).empty()) return 0;
  Rng rng({7, 0, 0, 0, Stream::mutation});
  fuzz::require_valid_decoding(*space, genome, space->random(rng), rng);
  return 0;
}
