// The dispatch schedule's events, without MPI: requests fill each worker up to
// its limit in the order given, and candidates added while others are out
// queue behind them, unless their priority puts them ahead; a candidate that throws is retried alone, never on a
// worker it threw on, and counts as invalid after its last try; when nothing
// is pending an idle worker copies the oldest request, the first answer
// counts and the other is dropped, late or not; a silent worker's candidates
// are taken back for the others, whoever answers first counts; an answer that
// does not fit what was sent is refused.
#include <gtest/gtest.h>

#include <vector>

#include "master/schedule.hpp"

namespace springbok::master {
namespace {

std::vector<AnswerItem> all_fine(const Assignment& a) {
  std::vector<AnswerItem> items;
  for (const IndividualId id : a.ids) items.push_back({id, false});
  return items;
}

std::vector<Decision> decisions_of(const std::vector<Decided>& decided) {
  std::vector<Decision> d;
  for (const Decided& x : decided) d.push_back(x.decision);
  return d;
}

TEST(Schedule, RequestsFillEachWorkerUpToItsLimitInTheOrderGiven) {
  Schedule s({1, 2}, 2, 3);
  s.add(std::vector<IndividualId>{14, 13, 12});
  const auto a = s.next_request(0, 2), b = s.next_request(0, 2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->ids, (std::vector<IndividualId>{14, 13}));
  EXPECT_EQ(b->ids, (std::vector<IndividualId>{12}));
  // a second batch while the first is out: it queues behind
  s.add(std::vector<IndividualId>{21, 20});
  EXPECT_FALSE(s.next_request(0, 2)) << "past its in-flight limit";
  const auto c = s.next_request(1, 2);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->ids, (std::vector<IndividualId>{21, 20}));
  EXPECT_FALSE(s.pending());
  EXPECT_THROW(s.add(std::vector<IndividualId>{13}), std::logic_error) << "an id still held";
  for (const auto* r : {&*a, &*b, &*c})
    for (const Decision d : decisions_of(s.answer(r == &*c ? 1 : 0, r->request_id, all_fine(*r))))
      EXPECT_EQ(d, Decision::settled);
  EXPECT_FALSE(s.in_flight());
  s.add(std::vector<IndividualId>{13});   // settled and out of every request: free again
  EXPECT_TRUE(s.pending());
}

TEST(Schedule, ALowerPriorityNumberGoesFirst) {
  Schedule s({1}, 3, 1);
  s.add(std::vector<IndividualId>{30, 31}, 3);
  s.add(std::vector<IndividualId>{10}, 1);
  s.add(std::vector<IndividualId>{32}, 3);
  s.add(std::vector<IndividualId>{11}, 1);
  const auto a = s.next_request(0, 2), b = s.next_request(0, 2), c = s.next_request(0, 2);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->ids, (std::vector<IndividualId>{10, 11}));
  EXPECT_EQ(b->ids, (std::vector<IndividualId>{30, 31}));
  EXPECT_EQ(c->ids, (std::vector<IndividualId>{32}));
}

TEST(Schedule, AThrownCandidateIsRetriedAloneElsewhereThenGivenUp) {
  Schedule s({10, 11, 12}, 1, 2);
  s.add(std::vector<IndividualId>{0, 1, 2});
  const auto first = s.next_request(0, 3);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->ids.size(), 3u);
  // candidate 1 threw on rank 10, the others are fine
  const auto decided = s.answer(0, first->request_id, std::vector<AnswerItem>{{0, false}, {1, true}, {2, false}});
  EXPECT_EQ(decisions_of(decided), (std::vector<Decision>{Decision::settled, Decision::retried, Decision::settled}));
  EXPECT_EQ(decided[1].threw_on, std::vector<int>{10});
  EXPECT_FALSE(s.next_request(0, 3)) << "sent back to the worker it threw on";
  const auto retry = s.next_request(1, 3);
  ASSERT_TRUE(retry);
  EXPECT_EQ(retry->ids, std::vector<IndividualId>{1});
  // its second try, of max_attempts 2, throws too: it is given up
  const auto last = s.answer(1, retry->request_id, std::vector<AnswerItem>{{1, true}});
  EXPECT_EQ(decisions_of(last), std::vector<Decision>{Decision::gave_up});
  EXPECT_EQ(last[0].threw_on, (std::vector<int>{10, 11}));
  EXPECT_FALSE(s.pending());
  EXPECT_FALSE(s.in_flight());
}

TEST(Schedule, AnIdleWorkerCopiesTheOldestRequestAndTheFirstAnswerCounts) {
  Schedule s({1, 2, 3}, 1, 3);
  s.add(std::vector<IndividualId>{0, 1});
  const auto slow = s.next_request(0, 1), other = s.next_request(1, 1);
  ASSERT_TRUE(slow && other);
  EXPECT_FALSE(s.next_copy(0)) << "a worker holding a request does not copy";
  const auto copy = s.next_copy(2);
  ASSERT_TRUE(copy);
  EXPECT_TRUE(copy->copy);
  EXPECT_EQ(copy->ids, slow->ids) << "the oldest request is copied";
  EXPECT_EQ(decisions_of(s.answer(2, copy->request_id, all_fine(*copy))), std::vector<Decision>{Decision::settled});
  EXPECT_EQ(decisions_of(s.answer(1, other->request_id, all_fine(*other))), std::vector<Decision>{Decision::settled});
  // the slow original is late now: its answer is dropped, from its own worker only
  EXPECT_THROW(s.answer(1, slow->request_id, all_fine(*slow)), ScheduleError);
  EXPECT_EQ(decisions_of(s.answer(0, slow->request_id, all_fine(*slow))), std::vector<Decision>{Decision::superseded});
  EXPECT_FALSE(s.in_flight());
  EXPECT_EQ(s.outstanding(0), 0);
}

TEST(Schedule, ASilentWorkersCandidatesAreTakenBackAndTheFirstAnswerCounts) {
  Schedule s({1, 2}, 2, 3);
  s.add(std::vector<IndividualId>{0, 1, 2, 3, 4});
  const auto a = s.next_request(0, 2), b = s.next_request(0, 2);   // rank 1 holds 0 1 and 2 3
  ASSERT_TRUE(a && b);
  EXPECT_EQ(s.take_back(0), 2u);
  EXPECT_EQ(s.take_back(0), 0u) << "taken back once";
  // ahead of candidate 4, in the order they were sent
  const auto again = s.next_request(1, 10);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->ids, (std::vector<IndividualId>{0, 1, 2, 3, 4}));
  EXPECT_FALSE(s.next_copy(1)) << "a silent worker's requests are not copied again";
  for (const Decision d : decisions_of(s.answer(1, again->request_id, all_fine(*again)))) EXPECT_EQ(d, Decision::settled);
  // the silent worker's answers come after all: dropped
  EXPECT_EQ(decisions_of(s.answer(0, a->request_id, all_fine(*a))),
            (std::vector<Decision>{Decision::superseded, Decision::superseded}));
  EXPECT_EQ(decisions_of(s.answer(0, b->request_id, all_fine(*b))),
            (std::vector<Decision>{Decision::superseded, Decision::superseded}));
  EXPECT_FALSE(s.in_flight());
  EXPECT_FALSE(s.pending());
}

TEST(Schedule, ASilentWorkerThatAnswersFirstCounts) {
  Schedule s({1, 2}, 1, 3);
  s.add(std::vector<IndividualId>{0, 1});
  const auto a = s.next_request(0, 2);
  ASSERT_TRUE(a);
  EXPECT_EQ(s.take_back(0), 1u);
  EXPECT_TRUE(s.pending());
  EXPECT_EQ(decisions_of(s.answer(0, a->request_id, all_fine(*a))),
            (std::vector<Decision>{Decision::settled, Decision::settled}));
  EXPECT_FALSE(s.pending()) << "settled: no longer pending";
  EXPECT_FALSE(s.next_request(1, 2));
  EXPECT_FALSE(s.in_flight());
  s.add(std::vector<IndividualId>{0, 1});   // none is held any more
}

TEST(Schedule, ASilentWorkersRequestAnIdleWorkerCopiedCountsAsLeftToOthers) {
  Schedule s({1, 2}, 1, 3);
  s.add(std::vector<IndividualId>{0});
  const auto a = s.next_request(0, 1);
  ASSERT_TRUE(a);
  const auto copy = s.next_copy(1);
  ASSERT_TRUE(copy);
  EXPECT_EQ(decisions_of(s.answer(1, copy->request_id, all_fine(*copy))), std::vector<Decision>{Decision::settled});
  EXPECT_EQ(s.take_back(0), 1u);
  EXPECT_FALSE(s.pending()) << "nothing of it is left to evaluate";
}

TEST(Schedule, AbandoningKeepsWhatASilentWorkerHolds) {
  Schedule s({1, 2}, 1, 3);
  s.add(std::vector<IndividualId>{0});
  const auto a = s.next_request(0, 1);
  ASSERT_TRUE(a);
  s.take_back(0);
  s.abandon();
  EXPECT_FALSE(s.pending());
  EXPECT_EQ(decisions_of(s.answer(0, a->request_id, all_fine(*a))), std::vector<Decision>{Decision::superseded});
  EXPECT_FALSE(s.in_flight());
}

TEST(Schedule, AbandonedCandidatesAreDroppedAndTheirAnswersSuperseded) {
  Schedule s({1, 2}, 1, 3);
  s.add(std::vector<IndividualId>{0, 1, 2});
  const auto out = s.next_request(0, 1);
  ASSERT_TRUE(out);
  s.abandon();
  EXPECT_FALSE(s.pending());
  EXPECT_FALSE(s.next_request(1, 2));
  EXPECT_EQ(decisions_of(s.answer(0, out->request_id, all_fine(*out))), std::vector<Decision>{Decision::superseded});
  EXPECT_FALSE(s.in_flight());
  s.add(std::vector<IndividualId>{0, 1, 2});   // none is held any more
}

TEST(Schedule, AnswersThatDoNotFitWhatWasSentAreRefused) {
  Schedule s({1, 2}, 1, 3);
  s.add(std::vector<IndividualId>{0, 1, 2});
  const auto a = s.next_request(0, 2);
  ASSERT_TRUE(a);
  EXPECT_THROW(s.answer(0, a->request_id + 100, all_fine(*a)), ScheduleError) << "an unknown request";
  EXPECT_THROW(s.answer(1, a->request_id, all_fine(*a)), ScheduleError) << "another worker's request";
  EXPECT_THROW(s.answer(0, a->request_id, std::vector<AnswerItem>{{0, false}}), ScheduleError) << "short";
  EXPECT_THROW(s.answer(0, a->request_id, std::vector<AnswerItem>{{0, false}, {0, false}}), ScheduleError)
      << "one candidate twice";
  try {
    s.answer(0, a->request_id, std::vector<AnswerItem>{{0, false}, {2, false}});
    ADD_FAILURE() << "took a candidate the request did not hold";
  } catch (const ScheduleError& e) {
    EXPECT_EQ(e.rank(), 1);
    EXPECT_NE(std::string(e.what()).find("individual i0.g0.n2, which it was not sent"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace springbok::master
