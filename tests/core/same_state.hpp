// Two states equal bit for bit: time, every position and every velocity.
#pragma once

#include <gtest/gtest.h>

#include "core/state.hpp"

namespace springbok::testing {

inline void expect_same_state(const State& a, const State& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.vz, b.vz);
}

}  // namespace springbok::testing
