#include "input/rebind.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(Rebind, TheFirstKeyPressedIsBound) {
  RebindCapture r;
  r.start(Control::GearUp);
  EXPECT_EQ(r.state(), RebindCapture::State::Listening);
  r.keyPressed("E");
  ASSERT_EQ(r.state(), RebindCapture::State::Bound);
  EXPECT_EQ(r.control(), Control::GearUp);
  EXPECT_EQ(bindingText(*r.result()), "key:E");
  r.keyPressed("Q");  // After binding nothing else is taken.
  EXPECT_EQ(bindingText(*r.result()), "key:E");
}

TEST(Rebind, AnAxisIsBoundWithTheWayItMovedFromRestAndNoiseIsIgnored) {
  RebindCapture r(RebindSettings{0.5, 5.0});
  r.start(Control::Brake);
  r.axisMoved("pad", "lefttrigger", -1.0);  // A trigger at rest reads -1.
  r.axisMoved("pad", "leftx", 0.02);
  r.axisMoved("pad", "leftx", -0.2);        // Noise on the stick: below the threshold.
  r.axisMoved("pad", "lefttrigger", -0.6);  // 0.4 from rest: not yet.
  EXPECT_EQ(r.state(), RebindCapture::State::Listening);
  r.axisMoved("pad", "lefttrigger", 0.3);
  ASSERT_EQ(r.state(), RebindCapture::State::Bound);
  // Resting at one end, it binds its whole travel: −1..1 reads 0..1.
  EXPECT_EQ(bindingText(*r.result()), "pedal:lefttrigger+@pad");
}

TEST(Rebind, APedalRestingHighBindsItsWholeTravelDownAndACentredAxisHalf) {
  RebindCapture r;
  r.start(Control::Throttle);
  r.axisMoved("wheel", "axis2", 1.0);
  r.axisMoved("wheel", "axis2", 0.2);
  ASSERT_EQ(r.state(), RebindCapture::State::Bound);
  EXPECT_EQ(bindingText(*r.result()), "pedal:axis2-@wheel");
  r.start(Control::Throttle);
  r.axisMoved("pad", "righttrigger", 0.0);  // SDL's triggers rest at 0: the half from 0 is all.
  r.axisMoved("pad", "righttrigger", 0.8);
  EXPECT_EQ(bindingText(*r.result()), "axis:righttrigger+@pad");
}

TEST(Rebind, AStickPushedLeftBindsTheNegativeDirection) {
  RebindCapture r;
  r.start(Control::SteerLeft);
  r.axisMoved("wheel", "leftx", 0.0);
  r.axisMoved("wheel", "leftx", -0.9);
  ASSERT_EQ(r.state(), RebindCapture::State::Bound);
  EXPECT_EQ(r.result()->direction, AxisDirection::Negative);
}

TEST(Rebind, TimesOutAndCanBeCancelled) {
  RebindCapture r(RebindSettings{0.5, 2.0});
  r.start(Control::Pause);
  r.tick(1.9);
  EXPECT_EQ(r.state(), RebindCapture::State::Listening);
  r.tick(0.2);
  EXPECT_EQ(r.state(), RebindCapture::State::TimedOut);
  r.keyPressed("P");
  EXPECT_FALSE(r.result());
  r.start(Control::Pause);
  r.cancel();
  EXPECT_EQ(r.state(), RebindCapture::State::Cancelled);
}

}  // namespace
}  // namespace redline
