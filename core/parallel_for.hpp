// Loops over the masses of one large model on the threads of its step
// (core/step_team.hpp). Serial runs never wake a thread.
#pragma once

#include <cstddef>

#include "core/step_team.hpp"

namespace springbok {

// body(i) for i in [0, n), each thread a contiguous share; threads <= 1: a plain loop.
template <class Body>
inline void parallel_for(std::size_t n, int threads, Body&& body) {
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  StepTeam::shared().run(threads, [&](std::size_t me, std::size_t count) {
    for (std::size_t i = n * me / count; i < n * (me + 1) / count; ++i) body(i);
  });
}

}  // namespace springbok
