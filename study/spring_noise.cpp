#include "study/spring_noise.hpp"

#include "evolution/distributions.hpp"
#include "evolution/random.hpp"

namespace springbok::study {

ModelSpec with_spring_noise(const ModelSpec& spec, double noise, std::uint64_t seed, std::uint32_t draw) {
  ModelSpec out = spec;
  Rng rng({seed, 0, 0, draw, Stream::mutation});
  for (SpringSpec& s : out.springs) {
    s.k *= 1.0 + noise * normal(rng);
    s.amplitude *= 1.0 + noise * normal(rng);
    s.phase *= 1.0 + noise * normal(rng);
  }
  return out;
}

}  // namespace springbok::study
