// The threads of a large model's step: the team runs every share once and
// takes callers in turn; the choice of one or all threads follows the step
// times it is given, and backs off from trials that lose.
#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/step_team.hpp"
#include "core/thread_choice.hpp"

namespace springbok {
namespace {

TEST(StepTeam, RunsEveryShareOnceAtAnyThreadCount) {
  for (int round = 0; round < 3; ++round)
    for (const int threads : {1, 2, 3, 5, 2, 4, 1}) {
      std::vector<std::atomic<int>> calls(static_cast<std::size_t>(threads));
      std::atomic<std::size_t> seen_count{0};
      StepTeam::shared().run(threads, [&](std::size_t me, std::size_t count) {
        ++calls[me];
        seen_count = count;
      });
      EXPECT_EQ(seen_count.load(), static_cast<std::size_t>(threads));
      for (const auto& c : calls) EXPECT_EQ(c.load(), 1);
    }
}

TEST(StepTeam, CallersFromTwoThreadsTakeTurns) {
  std::atomic<long> total{0};
  const auto caller = [&] {
    for (int i = 0; i < 300; ++i)
      StepTeam::shared().run(2, [&](std::size_t me, std::size_t) { total += static_cast<long>(me) + 1; });
  };
  std::thread a(caller), b(caller);
  a.join();
  b.join();
  EXPECT_EQ(total.load(), 2 * 300 * 3);
}

// Feeds the choice steps that take `one` seconds on one thread and `all` on all.
int steps_on_all(ThreadChoice& choice, int steps, double one, double all) {
  int on_all = 0;
  for (int k = 0; k < steps; ++k) {
    const bool many = choice.threads() > 1;
    on_all += many;
    choice.stepped(many ? all : one);
  }
  return on_all;
}

TEST(ThreadChoice, KeepsWhicheverIsFasterAndBacksOffFromTrialsThatLose) {
  ThreadChoice choice(2);
  EXPECT_EQ(choice.threads(), 2);  // free cores are assumed first
  // free cores: two threads twice as fast; one thread is tried now and then
  EXPECT_GT(steps_on_all(choice, 10000, 100e-6, 50e-6), 9900);
  EXPECT_EQ(choice.threads(), 2);
  // a busy core: two threads ten times slower than one; after the next trial
  // one thread, and trials of two threads (cut short at their first slow
  // step) ever rarer
  steps_on_all(choice, 5000, 100e-6, 1e-3);
  EXPECT_EQ(choice.threads(), 1);
  EXPECT_LT(steps_on_all(choice, 50000, 100e-6, 1e-3), 60);
  // the core is free again: back to two threads within one trial interval
  const int later = steps_on_all(choice, 10000, 100e-6, 50e-6);
  EXPECT_GT(later, 10000 - 4096 - 20);
  EXPECT_EQ(choice.threads(), 2);
}

TEST(ThreadChoice, StartsWhereTheLastChoiceEnded) {
  {
    ThreadChoice busy(2);
    steps_on_all(busy, 2000, 100e-6, 1e-3);  // a busy core: it ends on one thread
    ASSERT_EQ(busy.threads(), 1);
  }
  ThreadChoice next(2);
  EXPECT_EQ(next.threads(), 1);
  steps_on_all(next, 5000, 100e-6, 50e-6);  // free again
  EXPECT_EQ(next.threads(), 2);
}

TEST(ThreadChoice, OneThreadAllowedMeansOneThread) {
  ThreadChoice choice(1);
  EXPECT_EQ(steps_on_all(choice, 1000, 1e-3, 1e-6), 0);
}

}  // namespace
}  // namespace springbok
