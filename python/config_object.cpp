#include "python/config_object.hpp"

#include "body/random.hpp"

namespace springbok::python {

ConfigObject make_config_object(EvolutionConfig config, std::string source) {
  ConfigObject c{std::move(config), std::move(source), nullptr, {}};
  c.space = make_genome_space(c.config.genome, c.config.body, c.config.physics);
  Rng any({});   // any genome tells the kind and the sizes
  c.sample = c.space->random(any);
  return c;
}

}  // namespace springbok::python
