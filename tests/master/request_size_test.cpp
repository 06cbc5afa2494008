// How many candidates a request holds: the whole batch for a lone worker; with
// several, the timed size bounded by balance, a register of robots per thread
// and the worker's share.
#include "master/request_size.hpp"

#include <gtest/gtest.h>

namespace springbok::master {
namespace {

TEST(RequestSize, ALoneWorkerTakesTheWholeBatch) {
  const RequestSizing lone{.workers = 1, .seconds_per_candidate = 0.001};
  EXPECT_EQ(request_size(lone, 2, 4, 48), 48u);
  EXPECT_EQ(request_size(lone, 1, 1, 1000), 1000u);
  EXPECT_EQ(request_size(lone, 2, 4, 0), 1u);
}

TEST(RequestSize, ShortEvaluationsArePackedUpToTheBalanceBound) {
  // 2 workers x 2 in flight, 96 candidates: every slot refilled twice is 12 a request
  RequestSizing two{.workers = 2, .in_flight = 2, .target_request_s = 0.05, .seconds_per_candidate = 0.001};
  EXPECT_EQ(request_size(two, 1, 1, 96), 12u);    // 50 would take 50 ms, balance allows 12
  two.seconds_per_candidate = 0.01;
  EXPECT_EQ(request_size(two, 1, 1, 96), 5u);     // 5 take the 50 ms aimed at
}

TEST(RequestSize, EveryThreadGetsARegisterOfRobots) {
  RequestSizing two{.workers = 2, .in_flight = 2, .target_request_s = 0.05, .seconds_per_candidate = 1.0};
  EXPECT_EQ(request_size(two, 2, 4, 96), 8u);     // long evaluations: still 2 threads x 4 lanes
  two.seconds_per_candidate = 0.0;                 // not yet timed
  EXPECT_EQ(request_size(two, 2, 4, 96), 8u);
  EXPECT_EQ(request_size(two, 1, 1, 96), 1u);
}

TEST(RequestSize, NeverMoreThanTheWorkersShare) {
  const RequestSizing many{.workers = 16, .in_flight = 2, .seconds_per_candidate = 0.001};
  EXPECT_EQ(request_size(many, 2, 4, 20), 2u);     // a register each would be 8; 20 / 16 workers is 2
  EXPECT_EQ(request_size(many, 1, 1, 3), 1u);
}

}  // namespace
}  // namespace springbok::master
