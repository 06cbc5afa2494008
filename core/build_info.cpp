#include "core/build_info.hpp"

#include "build_commit.hpp"
#include "build_flags.hpp"

namespace springbok {

namespace {

std::string compiler() {
#if defined(__clang__)
  return "clang++ " __clang_version__;
#elif defined(__GNUC__)
  return "g++ " __VERSION__;
#else
  return "unknown";
#endif
}

std::string trimmed(std::string s) {
  const auto first = s.find_first_not_of(' '), last = s.find_last_not_of(' ');
  return first == std::string::npos ? std::string{} : s.substr(first, last - first + 1);
}

}  // namespace

const BuildInfo& build_info() {
  static const BuildInfo info{SPRINGBOK_VERSION, SPRINGBOK_COMMIT, SPRINGBOK_BUILD_TYPE, compiler(),
                              trimmed(SPRINGBOK_BUILD_FLAGS)};
  return info;
}

std::vector<BuildField> build_fields(SimdTarget simd) {
  const BuildInfo& b = build_info();
  return {{"version", b.version},
          {"commit", b.commit},
          {"build_type", b.build_type},
          {"compiler", b.compiler},
          {"simd", std::string(simd_target_name(simd))}};
}

std::string version_line(SimdTarget simd) {
  const BuildInfo& b = build_info();
  return "springbok " + b.version + " (commit " + b.commit + ", " + b.build_type + ", " + b.compiler + ", SIMD " +
         std::string(simd_target_name(simd)) + ")";
}

}  // namespace springbok
