// Multiplicative noise on a robot's springs: for the audit (1%: does the gait
// survive a real build's tolerances?) and the fidelity study's chaos floor
// (1e-12: how well is a fitness defined at all?).
#pragma once

#include <cstdint>

#include "core/model_spec.hpp"

namespace springbok::study {

// The same spec with every spring's k, b and c multiplied by (1 + noise z),
// z standard normal from the project's RNG, draw `draw` of seed `seed`.
ModelSpec with_spring_noise(const ModelSpec& spec, double noise, std::uint64_t seed, std::uint32_t draw);

}  // namespace springbok::study
