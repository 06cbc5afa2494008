// Compiles core/lane_kernel-inl.h once per SIMD target through Highway's
// foreach_target (this file includes itself again for each), then gathers the
// targets' kernels in one table. Which target runs is the caller's choice
// (lane_kernels(target)), not a process-wide one, so tests can step the same
// model on every target side by side.
// SSSE3 adds nothing to SSE4 for doubles; the SVE targets' sizeless vectors
// cannot be held in the structs the physics is written with
// (core/spring_law-inl.h), so aarch64 runs NEON.
// SPRINGBOK_UNRUNNABLE_SIMD (CMake's SPRINGBOK_SIMD_THIS_CPU_ONLY) drops the
// targets the build machine cannot run, for sanitizer builds.
#ifndef SPRINGBOK_UNRUNNABLE_SIMD
#define SPRINGBOK_UNRUNNABLE_SIMD 0
#endif
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS \
  (HWY_SSSE3 | HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | SPRINGBOK_UNRUNNABLE_SIMD)
#endif
// every target the compiler can emit, the scalar reference included, even
// when the build's own flags (-march=native) would make some of them redundant
#define HWY_COMPILE_ALL_ATTAINABLE

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/lane_kernel.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "core/lane_kernel-inl.h"

#if HWY_ONCE

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>


namespace springbok {

namespace {

struct CompiledTarget {
  SimdTarget target;
  std::int64_t hwy_target;  // Highway's bit for it
  LaneKernels (*make)(SimdTarget);
};

// Every target compiled in, widest first. HWY_TARGETS holds the targets this
// build compiles (CMake disables the ones springbok does not use).
constexpr CompiledTarget kCompiled[] = {
#if HWY_TARGETS & HWY_AVX3
    {SimdTarget::avx512, HWY_AVX3, &N_AVX3::make_lane_kernels},
#endif
#if HWY_TARGETS & HWY_AVX2
    {SimdTarget::avx2, HWY_AVX2, &N_AVX2::make_lane_kernels},
#endif
#if HWY_TARGETS & HWY_SSE4
    {SimdTarget::sse4, HWY_SSE4, &N_SSE4::make_lane_kernels},
#endif
#if HWY_TARGETS & HWY_NEON
    {SimdTarget::neon, HWY_NEON, &N_NEON::make_lane_kernels},
#endif
#if HWY_TARGETS & HWY_EMU128
    {SimdTarget::scalar, HWY_EMU128, &N_EMU128::make_lane_kernels},
#endif
#if HWY_TARGETS & HWY_SCALAR
    {SimdTarget::scalar, HWY_SCALAR, &N_SCALAR::make_lane_kernels},
#endif
};

bool cpu_runs(const CompiledTarget& c) {
  static const std::int64_t supported = hwy::SupportedTargets();  // asking costs microseconds
  return c.target == SimdTarget::scalar || (supported & c.hwy_target) != 0;
}

}  // namespace

std::vector<SimdTarget> compiled_simd_targets() {
  std::vector<SimdTarget> out;
  for (const CompiledTarget& c : kCompiled) out.push_back(c.target);
  return out;
}

std::vector<SimdTarget> available_simd_targets() {
  std::vector<SimdTarget> out;
  for (const CompiledTarget& c : kCompiled)
    if (cpu_runs(c)) out.push_back(c.target);
  return out;
}

const LaneKernels& lane_kernels(SimdTarget target) {
  // only the targets the CPU runs: even filling a table, a target's code may
  // use its instructions
  static const auto table = [] {
    std::array<LaneKernels, std::size(kCompiled)> t{};
    for (std::size_t i = 0; i < std::size(kCompiled); ++i)
      if (cpu_runs(kCompiled[i])) t[i] = kCompiled[i].make(kCompiled[i].target);
    return t;
  }();
  for (std::size_t i = 0; i < std::size(kCompiled); ++i)
    if (kCompiled[i].target == target) {
      if (!cpu_runs(kCompiled[i]))
        throw std::invalid_argument("SIMD target " + std::string(simd_target_name(target)) +
                                    ": this CPU does not run it");
      return table[i];
    }
  throw std::invalid_argument("SIMD target " + std::string(simd_target_name(target)) +
                              ": not compiled into this build");
}

std::size_t width_index(std::size_t width) {
  switch (width) {
    case 1: return 0;
    case 2: return 1;
    case 4: return 2;
    case 8: return 3;
  }
  throw std::invalid_argument("lane width " + std::to_string(width) + ": must be 1, 2, 4 or 8");
}

}  // namespace springbok

#endif  // HWY_ONCE
