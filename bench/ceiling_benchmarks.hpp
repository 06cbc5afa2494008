// ceiling/... benchmarks: not springbok's step but what this CPU allows the
// design at best (bench/ceiling_benchmarks.cpp).
#pragma once

#include "core/model_spec.hpp"

namespace springbok::bench {

void register_ceilings(const ModelSpec& cube, const ModelSpec& lattice_3,
                       const ModelSpec& lattice_10);

}  // namespace springbok::bench
