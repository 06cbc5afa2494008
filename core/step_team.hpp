// The threads that step one large model together: the caller and helpers that
// wait for each pass of the step. A helper waiting for work, or the caller
// waiting for the helpers, spins for a few microseconds (a pass is tens of
// microseconds, so a partner is usually about to arrive) and then sleeps on a
// futex, so that a team never holds a core another process needs: OpenMP's
// default waits spin for much longer, and beside a busy process such spinning
// turns a 2-thread step of 100 us into milliseconds (docs/PERFORMANCE.md).
// Robots of a batch still run on OpenMP threads, one robot per thread, where
// no pass waits for another.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

namespace springbok {

class StepTeam {
 public:
  // The process's team, started on first use.
  static StepTeam& shared();

  // Calls body(me, threads) for me in [0, threads) on that many threads, the
  // caller being 0, and returns when every call has returned. threads <= 1:
  // the caller alone, directly. Calls from two threads at once take turns.
  template <class Body>
  void run(int threads, Body&& body) {
    if (threads <= 1) {
      body(std::size_t{0}, std::size_t{1});
      return;
    }
    using B = std::remove_reference_t<Body>;
    dispatch(threads, &body, [](void* b, std::size_t me, std::size_t n) { (*static_cast<B*>(b))(me, n); });
  }

  StepTeam(const StepTeam&) = delete;
  StepTeam& operator=(const StepTeam&) = delete;

 private:
  StepTeam() = default;
  using Thunk = void (*)(void*, std::size_t, std::size_t);
  void dispatch(int threads, void* body, Thunk thunk);
};

}  // namespace springbok
