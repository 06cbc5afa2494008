// Loops over masses or springs that run under OpenMP only when asked. Entering
// an OpenMP region costs about a microsecond even with one thread, which is more
// than a whole step of a small robot, so serial runs never enter one.
#pragma once

#include <cstddef>

namespace springbok {

template <class Body>
inline void parallel_for(std::size_t n, bool parallel, Body&& body) {
  if (parallel) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) body(i);
  } else {
    for (std::size_t i = 0; i < n; ++i) body(i);
  }
}

}  // namespace springbok
