// The instruction sets the step is compiled for (core/lane_kernel.cpp, through
// Google Highway), chosen at run time. Every target computes the same bits:
// only how many robots or springs share a register differs.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace springbok {

enum class SimdTarget { scalar, sse4, avx2, avx512, neon, sve, sve2 };

std::string_view simd_target_name(SimdTarget target);

// Doubles per register of the target: 1 (scalar), 2 (SSE4, NEON), 4 (AVX2), 8 (AVX-512).
std::size_t simd_target_lanes(SimdTarget target);
std::optional<SimdTarget> simd_target_from_name(std::string_view name);

// Every name, for messages: "scalar, sse4, avx2, avx512, neon, sve, sve2".
std::string simd_target_names();

// The targets this binary holds, widest first, whether or not this CPU runs them.
std::vector<SimdTarget> compiled_simd_targets();

// The targets this binary holds that this CPU runs, widest first; scalar is
// always among them.
std::vector<SimdTarget> available_simd_targets();
bool simd_target_available(SimdTarget target);

// Names of available_simd_targets(), widest first, joined by ", ".
std::string available_simd_target_names();

// The target SPRINGBOK_SIMD names, or the widest available one when it is
// unset or empty. Throws std::invalid_argument naming the variable and the
// problem when it names no target or one this CPU cannot run.
SimdTarget simd_target_from_environment();

// What runs use when their options do not say: set_default_simd_target's
// target, else simd_target_from_environment() (read once).
SimdTarget default_simd_target();
void set_default_simd_target(SimdTarget target);

// Parses a --simd value (or SPRINGBOK_SIMD's, with `what` naming it in the
// message) against what this CPU runs; throws std::invalid_argument.
SimdTarget parse_simd_target(std::string_view name, std::string_view what);

}  // namespace springbok
