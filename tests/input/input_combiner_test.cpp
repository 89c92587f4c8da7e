#include "input/input_combiner.h"

#include <vector>

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(InputCombiner, TheDevicePushingFurthestWinsEachAxis) {
  DriverInput wheel;
  wheel.steer = -0.4f;
  wheel.throttle = 0.7f;
  DriverInput keyboard;
  keyboard.steer = 0.1f;
  keyboard.brake = 1.0f;
  const std::vector<DriverInput> d{wheel, keyboard};
  const DriverInput c = combineInputs(d);
  EXPECT_FLOAT_EQ(c.steer, -0.4f);
  EXPECT_FLOAT_EQ(c.throttle, 0.7f);
  EXPECT_FLOAT_EQ(c.brake, 1.0f);
}

TEST(InputCombiner, ButtonsOrAndTheFirstGearRequestIsTaken) {
  DriverInput a, b, c;
  b.handbrake = true;
  b.gear = GearRequest::Up;
  c.gear = GearRequest::Down;
  const std::vector<DriverInput> d{a, b, c};
  const DriverInput out = combineInputs(d);
  EXPECT_TRUE(out.handbrake);
  EXPECT_EQ(out.gear, GearRequest::Up);
}

TEST(InputCombiner, OutOfRangeDeviceValuesAreClamped) {
  DriverInput a;
  a.steer = 3.0f;
  a.throttle = -2.0f;
  const std::vector<DriverInput> d{a};
  const DriverInput out = combineInputs(d);
  EXPECT_FLOAT_EQ(out.steer, 1.0f);
  EXPECT_FLOAT_EQ(out.throttle, 0.0f);
  EXPECT_EQ(combineInputs({}).steer, 0.0f);
}

}  // namespace
}  // namespace redline
