#include "core/simd_target.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdlib>
#include <stdexcept>

namespace springbok {

namespace {

struct TargetInfo {
  SimdTarget target;
  std::string_view name;
  std::size_t lanes;  // doubles per register
};

// The one table of targets: parsing, printing, messages and tests all read it.
constexpr std::array<TargetInfo, 5> kTargets{{
    {SimdTarget::scalar, "scalar", 1},
    {SimdTarget::sse4, "sse4", 2},
    {SimdTarget::avx2, "avx2", 4},
    {SimdTarget::avx512, "avx512", 8},
    {SimdTarget::neon, "neon", 2},
}};

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

constexpr int kUnset = -1;
std::atomic<int> chosen{kUnset};

}  // namespace

std::string_view simd_target_name(SimdTarget target) {
  for (const TargetInfo& t : kTargets)
    if (t.target == target) return t.name;
  return "unknown";
}

std::size_t simd_target_lanes(SimdTarget target) {
  for (const TargetInfo& t : kTargets)
    if (t.target == target) return t.lanes;
  return 1;
}

std::optional<SimdTarget> simd_target_from_name(std::string_view name) {
  for (const TargetInfo& t : kTargets)
    if (t.name == name) return t.target;
  return std::nullopt;
}

std::string simd_target_names() {
  std::vector<std::string_view> names;
  for (const TargetInfo& t : kTargets) names.push_back(t.name);
  return join(names);
}

bool simd_target_available(SimdTarget target) {
  const std::vector<SimdTarget> all = available_simd_targets();
  return std::find(all.begin(), all.end(), target) != all.end();
}

std::string available_simd_target_names() {
  std::vector<std::string_view> names;
  for (SimdTarget t : available_simd_targets()) names.push_back(simd_target_name(t));
  return join(names);
}

SimdTarget parse_simd_target(std::string_view name, std::string_view what) {
  const std::optional<SimdTarget> target = simd_target_from_name(name);
  const std::string prefix = std::string(what) + "=" + std::string(name) + ": ";
  if (!target)
    throw std::invalid_argument(prefix + "no such SIMD target (the names are " +
                                simd_target_names() + ")");
  if (!simd_target_available(*target))
    throw std::invalid_argument(prefix + "this build on this CPU cannot run it (it runs " +
                                available_simd_target_names() + ")");
  return *target;
}

SimdTarget simd_target_from_environment() {
  const char* value = std::getenv("SPRINGBOK_SIMD");
  if (value == nullptr || *value == '\0') return available_simd_targets().front();
  return parse_simd_target(value, "SPRINGBOK_SIMD");
}

SimdTarget default_simd_target() {
  int t = chosen.load();
  if (t == kUnset) {
    t = static_cast<int>(simd_target_from_environment());
    int expected = kUnset;
    chosen.compare_exchange_strong(expected, t);
    t = chosen.load();
  }
  return static_cast<SimdTarget>(t);
}

void set_default_simd_target(SimdTarget target) { chosen.store(static_cast<int>(target)); }

}  // namespace springbok
