// What this binary is: its version, the commit it was built from and how it was
// compiled. `springbok --version`, the --json outputs, the run and trajectory
// files and the bench report all take it from here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/simd_target.hpp"

namespace springbok {

struct BuildInfo {
  std::string version;     // the project's (CMakeLists.txt)
  std::string commit;      // git commit, "-dirty" with uncommitted changes, or "unknown"
  std::string build_type;  // CMAKE_BUILD_TYPE
  std::string compiler;    // e.g. "g++ 12.2.0"
  std::string flags;       // the compile flags of the build type and the project
};

const BuildInfo& build_info();

struct BuildField {
  std::string_view name;
  std::string value;
};

// The fields a file or a JSON object records, in this order: version, commit,
// build_type, compiler, simd (the SIMD target the steps run on).
std::vector<BuildField> build_fields(SimdTarget simd);

// "springbok 0.1.0 (commit 2b0921b0a1c3, Release, g++ 12.2.0, SIMD avx2)".
std::string version_line(SimdTarget simd);

}  // namespace springbok
