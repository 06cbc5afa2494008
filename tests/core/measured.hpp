// Prints a measured value beside the test's verdict, so that a run of the test
// binary reproduces the figures quoted in docs/PHYSICS.md.
#pragma once

#include <iostream>
#include <string>

namespace springbok::testing {

inline void report(const std::string& what, double value, const std::string& unit = "") {
  std::cout << "[ measured ] " << what << " = " << value << (unit.empty() ? "" : " ") << unit
            << "\n";
}

}  // namespace springbok::testing
