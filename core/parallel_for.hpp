// Loops over masses or springs that run under OpenMP only when asked. Entering
// an OpenMP region costs about a microsecond even with one thread, which is more
// than a whole step of a small robot, so serial runs never enter one.
#pragma once

#include <cstddef>

namespace springbok {

// threads <= 1: a plain loop.
template <class Body>
inline void parallel_for(std::size_t n, int threads, Body&& body) {
  if (threads > 1) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) body(i);
  } else {
    for (std::size_t i = 0; i < n; ++i) body(i);
  }
}

}  // namespace springbok
