// --simd NAME on the commands that simulate: the SIMD target every run of the
// process uses (core/simd_target.hpp), instead of SPRINGBOK_SIMD's or the
// widest the CPU runs.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace springbok {

void add_simd_option(CLI::App* command, std::string& value);

// Makes `value` (when not empty) the default target; throws
// std::invalid_argument naming --simd and the problem.
void apply_simd_option(const std::string& value);

}  // namespace springbok
