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

TEST(LapDelta, KeepsTheFirstTimeEachDistanceWasReached) {
  // The reference car stopped (50 m twice) and rolled back (40 m): the first passage counts.
  const LapDelta best({{0, 0}, {50, 2}, {50, 5}, {40, 6}, {60, 9}});
  ASSERT_EQ(best.samples().size(), 3u);
  EXPECT_DOUBLE_EQ(*best.timeAtS(50), 2);
  EXPECT_DOUBLE_EQ(*best.timeAtS(55), 2 + 0.5 * 7);
}

}  // namespace
}  // namespace redline
