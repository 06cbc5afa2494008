// DispatchStats: utilisation counts thread-seconds of simulation over the
// simulating threads' wall time, and totals add up over batches.
#include "master/dispatch_stats.hpp"

#include <gtest/gtest.h>

namespace springbok::master {
namespace {

EvaluationCost cost(double thread_s, std::uint32_t lanes = 1, double fill = 1.0) {
  EvaluationCost c;
  c.thread_s = thread_s;
  c.lanes = lanes;
  c.lane_fill = fill;
  return c;
}

TEST(DispatchStats, UtilisationIsThreadSecondsOverThreadsTimesWall) {
  DispatchStats d;
  d.threads = 2;
  d.wall_s = 1.0;
  d.add_evaluation(cost(0.5));
  d.add_evaluation(cost(0.9));
  EXPECT_DOUBLE_EQ(d.thread_busy_s, 1.4);
  EXPECT_DOUBLE_EQ(d.utilisation(), 0.7);  // 1.4 thread-seconds of 2 x 1 s
  EXPECT_EQ(d.evaluation_s, (std::vector<double>{0.5, 0.9}));
}

TEST(DispatchStats, NoThreadsOrNoTimeIsNoUtilisation) {
  DispatchStats d;
  d.add_evaluation(cost(0.5));
  d.wall_s = 1.0;
  EXPECT_EQ(d.utilisation(), 0.0);  // threads unknown
  d.threads = 1;
  d.wall_s = 0.0;
  EXPECT_EQ(d.utilisation(), 0.0);
}

TEST(DispatchStats, TotalsAddBusyTimeAndWallOverBatches) {
  DispatchStats total, a, b;
  a.threads = b.threads = 4;
  a.wall_s = 1.0;
  b.wall_s = 3.0;
  a.add_evaluation(cost(2.0, 4, 0.5));
  b.add_evaluation(cost(10.0));
  total.add(a);
  total.add(b);
  EXPECT_EQ(total.threads, 4);
  EXPECT_DOUBLE_EQ(total.thread_busy_s, 12.0);
  EXPECT_DOUBLE_EQ(total.utilisation(), 12.0 / (4 * 4.0));
  EXPECT_EQ(total.side_by_side, 1u);
  EXPECT_DOUBLE_EQ(total.lane_fill_sum, 0.5);
}

}  // namespace
}  // namespace springbok::master
