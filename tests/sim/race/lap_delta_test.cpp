// The live lap delta against a reference lap of (distance, time) samples.

#include "sim/race/lap_delta.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(LapDelta, InterpolatesTheReferenceTimeBetweenSamples) {
  // 0 m at 0 s, 100 m at 4 s, 300 m at 10 s.
  const LapDelta best({{0, 0}, {100, 4}, {300, 10}});
  ASSERT_TRUE(best.valid());
  EXPECT_DOUBLE_EQ(*best.timeAtS(0), 0);
  EXPECT_DOUBLE_EQ(*best.timeAtS(50), 2);
  EXPECT_DOUBLE_EQ(*best.timeAtS(100), 4);
  EXPECT_DOUBLE_EQ(*best.timeAtS(200), 7);
  EXPECT_DOUBLE_EQ(*best.timeAtS(300), 10);
}

TEST(LapDelta, IsNegativeAheadAndPositiveBehind) {
  const LapDelta best({{0, 0}, {100, 4}, {300, 10}});
  EXPECT_NEAR(*best.deltaS(200, 6.5), -0.5, 1e-12);  // There half a second sooner: ahead.
  EXPECT_NEAR(*best.deltaS(200, 7.25), 0.25, 1e-12);
  EXPECT_NEAR(*best.deltaS(50, 2), 0, 1e-12);
}

TEST(LapDelta, HasNoValueOutsideTheReferenceLap) {
  const LapDelta best({{10, 1}, {100, 4}});
  EXPECT_FALSE(best.deltaS(5, 1));
  EXPECT_FALSE(best.deltaS(100.5, 4));
  EXPECT_FALSE(LapDelta().deltaS(0, 0));
  EXPECT_FALSE(LapDelta({{0, 0}}).valid());
}

TEST(LapDelta, KeepsTheLastTimeEachDistanceWasLeft) {
  // The reference car waited at the start (0 m until 3 s), then stopped at 50 m and rolled back
  // to 40 m: each distance's time is when the car moved on from it.
  const LapDelta best({{0, 0}, {0, 1}, {0, 3}, {25, 4}, {50, 5}, {50, 7}, {40, 8}, {60, 9}});
  ASSERT_EQ(best.samples().size(), 4u);
  EXPECT_DOUBLE_EQ(*best.timeAtS(0), 3);
  EXPECT_DOUBLE_EQ(*best.timeAtS(25), 4);
  EXPECT_DOUBLE_EQ(*best.timeAtS(50), 8);
  EXPECT_DOUBLE_EQ(*best.timeAtS(55), 8.5);
  // Times stay in order, so the interpolation never runs backwards.
  for (std::size_t i = 1; i < best.samples().size(); ++i) {
    EXPECT_GE(best.samples()[i].time_s, best.samples()[i - 1].time_s);
  }
}

}  // namespace
}  // namespace redline
