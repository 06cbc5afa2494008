// What an exception says to a user: its message, and for a failed allocation,
// which says only "std::bad_alloc", what happened.
#pragma once

#include <exception>
#include <new>
#include <string>

namespace springbok {

inline std::string error_text(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory: the run needs more memory than this machine has left (" + std::string(e.what()) + ")";
  return e.what();
}

}  // namespace springbok
