// Checks of numeric command-line options with messages a user reads
// ("--seed: must be 0 or more, got -1"), where CLI11's own print the range
// of a double to its last digit.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

namespace springbok {

// `above_zero`: more than 0; else 0 or more. Text that is not a finite number is refused too.
inline CLI::Validator sign_check(bool above_zero) {
  return CLI::Validator(
      [above_zero](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return "must be a number, got " + text;
        if (above_zero ? v > 0 : v >= 0) return "";
        return std::string(above_zero ? "must be more than 0" : "must be 0 or more") + ", got " + text;
      },
      above_zero ? "NUMBER > 0" : "NUMBER >= 0");
}

inline CLI::Validator non_negative() { return sign_check(false); }
inline CLI::Validator positive() { return sign_check(true); }

}  // namespace springbok
