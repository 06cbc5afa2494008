// ceiling/... benchmarks: not springbok's step but what this CPU allows the
// design at best (bench/ceiling_benchmarks.cpp).
#pragma once

namespace springbok::bench {

void register_ceilings();

}  // namespace springbok::bench
