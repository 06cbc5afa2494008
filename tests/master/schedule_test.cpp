// The dispatch schedule's events, without MPI: requests fill each worker up to
// its limit in the order given; a candidate that throws is retried alone,
// never on a worker it threw on, and counts as invalid after its last try; at
// the end of a batch an idle worker copies the oldest request, the first
// answer counts and the other is dropped, late or not; an answer that does
// not fit what was sent is refused.
#include <gtest/gtest.h>

#include <vector>

#include "master/schedule.hpp"

namespace springbok::master {
namespace {

std::vector<std::size_t> in_order(std::size_t n) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  return order;
}

std::vector<AnswerItem> all_fine(const Assignment& a) {
  std::vector<AnswerItem> items;
  for (const std::size_t i : a.items) items.push_back({i, false});
  return items;
}

TEST(Schedule, RequestsFillEachWorkerUpToItsLimitInTheOrderGiven) {
  Schedule s({1, 2}, 2, 3);
  const std::vector<std::size_t> order{4, 3, 2, 1, 0};
  s.begin(5, order);
  const auto a = s.next_request(0, 2), b = s.next_request(0, 2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->items, (std::vector<std::size_t>{4, 3}));
  EXPECT_EQ(b->items, (std::vector<std::size_t>{2, 1}));
  EXPECT_FALSE(s.next_request(0, 2)) << "past its in-flight limit";
  const auto c = s.next_request(1, 2);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->items, (std::vector<std::size_t>{0}));
  EXPECT_FALSE(s.pending());
  for (const auto* r : {&*a, &*b, &*c}) {
    const auto decisions = s.answer(r == &*c ? 1 : 0, r->request_id, all_fine(*r));
    for (const Decision d : decisions) EXPECT_EQ(d, Decision::settled);
  }
  EXPECT_TRUE(s.settled());
}

TEST(Schedule, AThrownCandidateIsRetriedAloneElsewhereThenGivenUp) {
  Schedule s({10, 11, 12}, 1, 2);
  s.begin(3, in_order(3));
  const auto first = s.next_request(0, 3);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->items.size(), 3u);
  // item 1 threw on rank 10, the others are fine
  const auto decisions = s.answer(0, first->request_id, std::vector<AnswerItem>{{0, false}, {1, true}, {2, false}});
  EXPECT_EQ(decisions, (std::vector<Decision>{Decision::settled, Decision::retried, Decision::settled}));
  EXPECT_EQ(s.failed_on(1), std::vector<int>{10});
  EXPECT_FALSE(s.next_request(0, 3)) << "sent back to the worker it threw on";
  const auto retry = s.next_request(1, 3);
  ASSERT_TRUE(retry);
  EXPECT_EQ(retry->items, std::vector<std::size_t>{1});
  // its second try, of max_attempts 2, throws too: it is given up
  EXPECT_EQ(s.answer(1, retry->request_id, std::vector<AnswerItem>{{1, true}}),
            std::vector<Decision>{Decision::gave_up});
  EXPECT_EQ(s.failed_on(1), (std::vector<int>{10, 11}));
  EXPECT_TRUE(s.settled());
}

TEST(Schedule, AnIdleWorkerCopiesTheOldestRequestAndTheFirstAnswerCounts) {
  Schedule s({1, 2, 3}, 1, 3);
  s.begin(2, in_order(2));
  const auto slow = s.next_request(0, 1), other = s.next_request(1, 1);
  ASSERT_TRUE(slow && other);
  EXPECT_FALSE(s.next_copy(0)) << "a worker holding a request does not copy";
  const auto copy = s.next_copy(2);
  ASSERT_TRUE(copy);
  EXPECT_TRUE(copy->copy);
  EXPECT_EQ(copy->items, slow->items) << "the oldest request is copied";
  EXPECT_EQ(s.answer(2, copy->request_id, all_fine(*copy)), std::vector<Decision>{Decision::settled});
  EXPECT_EQ(s.answer(1, other->request_id, all_fine(*other)), std::vector<Decision>{Decision::settled});
  ASSERT_TRUE(s.settled());
  s.end();
  // the slow original is late now: its answer is dropped, from its own worker only
  EXPECT_TRUE(s.late(slow->request_id));
  EXPECT_THROW(s.answer(1, slow->request_id, {}), ScheduleError);
  EXPECT_TRUE(s.answer(0, slow->request_id, {}).empty());
  EXPECT_FALSE(s.has_late());
  EXPECT_EQ(s.outstanding(0), 0);
}

TEST(Schedule, AnswersThatDoNotFitWhatWasSentAreRefused) {
  Schedule s({1, 2}, 1, 3);
  s.begin(3, in_order(3));
  const auto a = s.next_request(0, 2);
  ASSERT_TRUE(a);
  EXPECT_THROW(s.answer(0, a->request_id + 100, all_fine(*a)), ScheduleError) << "an unknown request";
  EXPECT_THROW(s.answer(1, a->request_id, all_fine(*a)), ScheduleError) << "another worker's request";
  EXPECT_THROW(s.answer(0, a->request_id, std::vector<AnswerItem>{{0, false}}), ScheduleError) << "short";
  try {
    s.answer(0, a->request_id, std::vector<AnswerItem>{{0, false}, {2, false}});
    ADD_FAILURE() << "took a candidate the request did not hold";
  } catch (const ScheduleError& e) {
    EXPECT_EQ(e.rank(), 1);
    EXPECT_NE(std::string(e.what()).find("a candidate it did not hold"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace springbok::master
