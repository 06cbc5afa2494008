#include "core/step_team.hpp"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace springbok {

namespace {

// About 10-30 us of spinning before a waiting thread sleeps: longer than the
// gap between a pass's threads arriving on free cores, far shorter than the
// time slice a descheduled partner costs on a busy machine.
constexpr int kSpins = 4000;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Waits until `value` differs from `old`: spinning first, then asleep.
std::uint32_t wait_change(const std::atomic<std::uint32_t>& value, std::uint32_t old) {
  for (int i = 0; i < kSpins; ++i) {
    const std::uint32_t now = value.load(std::memory_order_acquire);
    if (now != old) return now;
    pause();
  }
  std::uint32_t now;
  while ((now = value.load(std::memory_order_acquire)) == old) value.wait(old, std::memory_order_acquire);
  return now;
}

struct Job {
  void* body = nullptr;
  void (*thunk)(void*, std::size_t, std::size_t) = nullptr;
  std::size_t threads = 0;
};

class Pool {
 public:
  ~Pool() {
    stopping_.store(true, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    for (std::thread& t : helpers_) t.join();
  }

  void run(std::size_t threads, const Job& job) {
    const std::lock_guard<std::mutex> one_caller(use_);
    while (helpers_.size() + 1 < threads) {
      // a new helper waits for the job after the one it was born in
      const std::size_t me = helpers_.size() + 1;
      const std::uint32_t born = generation_.load(std::memory_order_relaxed);
      helpers_.emplace_back([this, me, born] { serve(me, born); });
    }
    job_ = job;
    // every helper answers, working or not, so that none reads job_ late
    remaining_.store(static_cast<std::uint32_t>(helpers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    job.thunk(job.body, 0, threads);
    std::uint32_t left = remaining_.load(std::memory_order_acquire);
    while (left != 0) left = wait_change(remaining_, left);
  }

 private:
  void serve(std::size_t me, std::uint32_t seen) {
    for (;;) {
      seen = wait_change(generation_, seen);
      if (stopping_.load(std::memory_order_relaxed)) return;
      const Job job = job_;
      if (me < job.threads) job.thunk(job.body, me, job.threads);
      if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) remaining_.notify_one();
    }
  }

  std::mutex use_;
  std::vector<std::thread> helpers_;
  Job job_;
  std::atomic<std::uint32_t> generation_{0};  // a new job each time it changes
  std::atomic<std::uint32_t> remaining_{0};   // helpers yet to answer it
  std::atomic<bool> stopping_{false};
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

StepTeam& StepTeam::shared() {
  static StepTeam team;
  return team;
}

void StepTeam::dispatch(int threads, void* body, Thunk thunk) {
  pool().run(static_cast<std::size_t>(threads), {body, thunk, static_cast<std::size_t>(threads)});
}

}  // namespace springbok
