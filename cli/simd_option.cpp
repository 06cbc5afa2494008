#include "cli/simd_option.hpp"

#include <CLI/CLI.hpp>

#include "core/simd_target.hpp"

namespace springbok {

void add_simd_option(CLI::App* command, std::string& value) {
  command->add_option("--simd", value,
                      "SIMD target of the step (" + simd_target_names() +
                          "; default: SPRINGBOK_SIMD, else the widest this CPU runs: " +
                          std::string(simd_target_name(available_simd_targets().front())) + ")");
}

void apply_simd_option(const std::string& value) {
  if (!value.empty()) set_default_simd_target(parse_simd_target(value, "--simd"));
}

}  // namespace springbok
