// The hang rule without MPI or a clock: a request's limit is hang_after times
// its expected time with a floor, nothing is overdue before the first
// estimate, a queued request is timed from when the worker could start it,
// a hung worker is reported once and is back when it answers.
#include <gtest/gtest.h>

#include "master/hang_watch.hpp"

namespace springbok::master {
namespace {

const WatchClock::time_point t0{};

WatchClock::time_point at(double s) {
  return t0 + std::chrono::duration_cast<WatchClock::duration>(std::chrono::duration<double>(s));
}

TEST(HangWatch, TheLimitIsAMultipleOfTheExpectedTimeWithAFloor) {
  const WorkersConfig rule{.hang_after = 10.0, .hang_floor = 2.0};
  EXPECT_FALSE(time_limit(rule, 0.0, 4)) << "no estimate yet";
  EXPECT_DOUBLE_EQ(*time_limit(rule, 0.01, 4), 2.0) << "0.4 s expected x 10 is under the floor";
  EXPECT_DOUBLE_EQ(*time_limit(rule, 0.1, 4), 4.0);
  EXPECT_DOUBLE_EQ(*time_limit(rule, 0.1, 8), 8.0) << "twice the candidates, twice the time";
}

TEST(HangWatch, NothingIsOverdueBeforeTheFirstEstimate) {
  HangWatch watch(2, {.hang_after = 10.0, .hang_floor = 1.0}, t0);
  watch.sent(0, 1, 4, t0);
  EXPECT_FALSE(watch.next_deadline(0.0));
  EXPECT_TRUE(watch.take_overdue(at(1e6), 0.0).empty());
}

TEST(HangWatch, AQueuedRequestIsTimedFromWhenTheWorkerCouldStartIt) {
  HangWatch watch(1, {.hang_after = 10.0, .hang_floor = 1.0}, t0);
  watch.sent(0, 1, 2, t0);
  watch.sent(0, 2, 2, t0);   // queued behind request 1
  EXPECT_EQ(*watch.next_deadline(0.1), at(2.0));
  EXPECT_FALSE(watch.answered(0, 1, at(1.5)));
  // request 2 began when request 1 was answered, not when it was sent
  EXPECT_EQ(*watch.next_deadline(0.1), at(3.5));
  EXPECT_TRUE(watch.take_overdue(at(3.4), 0.1).empty());
  const std::vector<Overdue> late = watch.take_overdue(at(3.6), 0.1);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].request_id, 2u);
  EXPECT_EQ(late[0].size, 2u);
  EXPECT_NEAR(late[0].held_s, 2.1, 1e-9);
  EXPECT_DOUBLE_EQ(late[0].limit_s, 2.0);
}

TEST(HangWatch, AHungWorkerIsReportedOnceAndIsBackWhenItAnswers) {
  HangWatch watch(2, {.hang_after = 10.0, .hang_floor = 1.0}, t0);
  watch.sent(0, 1, 1, t0);
  watch.sent(1, 2, 1, t0);
  EXPECT_FALSE(watch.answered(1, 2, at(0.1)));
  ASSERT_EQ(watch.take_overdue(at(1.5), 0.01).size(), 1u);
  EXPECT_TRUE(watch.hung(0));
  EXPECT_FALSE(watch.hung(1)) << "an idle worker is not silent";
  EXPECT_FALSE(watch.all_hung());
  EXPECT_TRUE(watch.take_overdue(at(100.0), 0.01).empty()) << "reported once";
  EXPECT_FALSE(watch.next_deadline(0.01)) << "the other worker holds nothing";
  EXPECT_EQ(watch.hung_workers(), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(watch.answered(0, 1, at(120.0))) << "a late answer: it is back";
  EXPECT_FALSE(watch.hung(0));
}

TEST(HangWatch, EveryWorkerSilentIsAllHung) {
  HangWatch watch(2, {.hang_after = 10.0, .hang_floor = 1.0}, t0);
  watch.sent(0, 1, 1, t0);
  watch.sent(1, 2, 1, at(0.5));
  EXPECT_EQ(watch.take_overdue(at(1.2), 0.01).size(), 1u);
  EXPECT_FALSE(watch.all_hung());
  EXPECT_EQ(watch.take_overdue(at(1.6), 0.01).size(), 1u);
  EXPECT_TRUE(watch.all_hung());
}

}  // namespace
}  // namespace springbok::master
