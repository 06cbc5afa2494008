// Run configs (evolution/config_file.hpp): any bytes give a config that
// validates, or a ConfigError. An accepted config makes its genome space,
// whose random genomes are valid and decode to valid models.
#include <cstdint>
#include <string_view>

#include "body/genome_space.hpp"
#include "evolution/config_file.hpp"
#include "fuzz_support.hpp"
#include "genome_invariants.hpp"

using namespace springbok;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  EvolutionConfig config;
  try {
    // body.scene names the scenes of the source tree, as the seeds do
    config = parse_config(text, "fuzz.toml", SPRINGBOK_SOURCE_DIR "/scenes");
  } catch (const ConfigError&) {
    return 0;
  }
  fuzz::require(!validate(config).has_value(), "an accepted config validates");
  const auto space = make_genome_space(config.genome, config.body, config.physics);
  fuzz::require(space != nullptr, "an accepted config has a genome space");
  Rng rng({config.run.seed, 0, 0, 0, Stream::initial});
  const Genome genome = space->random(rng);
  const std::string problem = space->check(genome);
  if (!problem.empty()) std::fprintf(stderr, "random genome: %s\n", problem.c_str());
  fuzz::require(problem.empty(), "a random genome is valid");
  fuzz::require_valid_decoding(*space, genome, space->random(rng), rng);
  return 0;
}
