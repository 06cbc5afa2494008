#include "cli/source_tree.hpp"

#include <optional>
#include <system_error>

#ifndef SPRINGBOK_SOURCE_DIR
#error "SPRINGBOK_SOURCE_DIR must name the source tree (set in cli/CMakeLists.txt)"
#endif
#ifndef SPRINGBOK_PREFIX_FROM_BIN
#error "SPRINGBOK_PREFIX_FROM_BIN and SPRINGBOK_DATA_FROM_PREFIX must be set (cli/CMakeLists.txt)"
#endif

namespace springbok {

namespace {

namespace fs = std::filesystem;

// the folder this binary runs from (/proc/self/exe: the file itself, links followed)
std::optional<fs::path> binary_folder() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error || exe.empty()) return std::nullopt;
  return exe.parent_path();
}

// PREFIX, when this binary is PREFIX/bin/springbok with its installed files
// beside it (relative, so a moved prefix still finds them)
std::optional<fs::path> install_prefix() {
  const auto bin = binary_folder();
  if (!bin) return std::nullopt;
  fs::path prefix = (*bin / SPRINGBOK_PREFIX_FROM_BIN).lexically_normal();
  if (!prefix.has_filename()) prefix = prefix.parent_path();   // "/opt/springbok/", from bin/..
  std::error_code error;
  if (!fs::exists(prefix / SPRINGBOK_DATA_FROM_PREFIX / "launch" / "slurm_run.sh", error)) return std::nullopt;
  return prefix;
}

}  // namespace

fs::path source_tree() {
  static const fs::path tree = [] {
    const auto prefix = install_prefix();
    return prefix ? *prefix / SPRINGBOK_DATA_FROM_PREFIX : fs::path(SPRINGBOK_SOURCE_DIR);
  }();
  return tree;
}

std::string install_line() {
  if (const auto prefix = install_prefix()) return "installed at " + prefix->string();
  const auto bin = binary_folder();
  return "build tree at " + (bin ? bin->string() : std::string("?")) + ", source " + SPRINGBOK_SOURCE_DIR;
}

}  // namespace springbok
