#include "input/keyboard_ramp.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(KeyboardRamp, AHeldKeyRampsAtItsRateNotAStep) {
  KeyboardRamp r(2.5, 5.0);
  EXPECT_NEAR(r.update(1.0, 0.1), 0.25, 1e-12);
  EXPECT_NEAR(r.update(1.0, 0.1), 0.5, 1e-12);
  for (int i = 0; i < 10; ++i) r.update(1.0, 0.1);
  EXPECT_EQ(r.value(), 1.0);  // Stops at the target.
}

TEST(KeyboardRamp, ReleasedReturnsAtTheFasterRate) {
  KeyboardRamp r(2.5, 5.0);
  for (int i = 0; i < 4; ++i) r.update(1.0, 0.1);  // 1.0
  EXPECT_NEAR(r.update(0.0, 0.1), 0.5, 1e-12);
  EXPECT_NEAR(r.update(0.0, 0.1), 0.0, 1e-12);
  EXPECT_EQ(r.update(0.0, 0.1), 0.0);
}

TEST(KeyboardRamp, ReversingReturnsThroughZeroThenRises) {
  KeyboardRamp r(2.5, 5.0);
  r.update(1.0, 0.1);                               // 0.25
  EXPECT_NEAR(r.update(-1.0, 0.1), 0.0, 1e-12);     // Return rate, stops at 0.
  EXPECT_NEAR(r.update(-1.0, 0.1), -0.25, 1e-12);   // Then the rise rate to the left.
}

}  // namespace
}  // namespace redline
