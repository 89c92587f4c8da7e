#include "sim/ai/pedal_control.h"

#include <gtest/gtest.h>

#include <cmath>

namespace redline {
namespace {

TEST(DriveShare, IsWhatTheFrictionCircleLeaves) {
  EXPECT_DOUBLE_EQ(driveShare(0, 10), 1.0);
  EXPECT_NEAR(driveShare(5, 10), std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(driveShare(-5, 10), std::sqrt(0.75), 1e-12);
  EXPECT_DOUBLE_EQ(driveShare(12, 10), 0.0);
}

TEST(Pedals, BrakeAsThePlanDeceleratesWithoutWaitingForAnError) {
  const AiDriverSettings s;
  PedalDemand d;
  d.error_mps = -0.01;  // On the plan's speed, as good as.
  d.planned_decel_mps2 = 8;
  d.drag_decel_mps2 = 1;
  d.full_brake_mps2 = 14;
  d.grip_decel_mps2 = 10;
  DriverInput in;
  setPedals(d, s, in);
  EXPECT_NEAR(in.brake, (8.0 - 1.0) / 14 + s.brake_gain_per_mps * 0.01, 1e-6);
  EXPECT_EQ(in.throttle, 0.0f);
  // Far over the plan: more pedal, but never past what the tires' grip can use.
  d.error_mps = -10;
  setPedals(d, s, in);
  EXPECT_NEAR(in.brake, 10.0 / 14, 1e-6);
}

TEST(Pedals, WithoutFeedForwardOnlyTheSpeedErrorBrakes) {
  AiDriverSettings s;
  s.feed_forward_pedals = false;
  PedalDemand d;
  d.error_mps = -0.5;  // Inside the lift band: a lift, no brake, however hard the plan brakes.
  d.planned_decel_mps2 = 8;
  DriverInput in;
  setPedals(d, s, in);
  EXPECT_EQ(in.brake, 0.0f);
  EXPECT_NEAR(in.throttle, s.cruise_throttle - s.lift_gain_per_mps * 0.5, 1e-6);
}

TEST(Pedals, TheThrottleStaysInsideTheFrictionCircle) {
  const AiDriverSettings s;
  PedalDemand d;
  d.error_mps = 5;  // Well under the target: full throttle on a straight...
  DriverInput in;
  setPedals(d, s, in);
  EXPECT_EQ(in.throttle, 1.0f);
  d.drive_share = 0;  // ...but at the limit of cornering, only what holds the speed.
  setPedals(d, s, in);
  EXPECT_NEAR(in.throttle, s.cruise_throttle, 1e-6);
  d.drive_share = 0.5;
  setPedals(d, s, in);
  EXPECT_NEAR(in.throttle, s.cruise_throttle + (1 - s.cruise_throttle) * 0.5, 1e-6);
}

TEST(Pedals, UnderThePlanInItsBrakingZoneBrakeLessNotThrottle) {
  const AiDriverSettings s;
  PedalDemand d;
  d.planned_decel_mps2 = 8;
  d.drag_decel_mps2 = 1;
  d.full_brake_mps2 = 14;
  d.grip_decel_mps2 = 10;
  DriverInput in;
  // A little under the target: the plan's braking less brake_gain per m/s, no throttle (the
  // pedals used to jump to the cruise throttle here, and back to the brake a tick later).
  d.error_mps = 1;
  setPedals(d, s, in);
  EXPECT_NEAR(in.brake, 7.0 / 14 - s.brake_gain_per_mps * 1, 1e-6);
  EXPECT_EQ(in.throttle, 0.0f);
  // The brake eases off continuously through zero error.
  d.error_mps = 0.001;
  DriverInput just_under;
  setPedals(d, s, just_under);
  d.error_mps = -0.001;
  DriverInput just_over;
  setPedals(d, s, just_over);
  EXPECT_NEAR(just_under.brake, just_over.brake, 1e-3);
  // So far under that the plan's braking is used up: off the brake, on the throttle.
  d.error_mps = 7.0 / 14 / s.brake_gain_per_mps + 0.5;
  DriverInput well_under;
  setPedals(d, s, well_under);
  EXPECT_EQ(well_under.brake, 0.0f);
  EXPECT_GT(well_under.throttle, 0.0f);
}

TEST(Pedals, BrakingBeyondThePlanStaysInsideTheFrictionCircle) {
  const AiDriverSettings s;
  PedalDemand d;
  d.planned_decel_mps2 = 4;
  d.drag_decel_mps2 = 1;
  d.full_brake_mps2 = 14;
  d.grip_decel_mps2 = 10;
  d.error_mps = -20;  // Far over the target (a car ahead braking): as much as the tires give...
  DriverInput straight;
  setPedals(d, s, straight);
  EXPECT_NEAR(straight.brake, 10.0 / 14, 1e-6);
  d.drive_share = 0.6;  // ...but cornering, only the circle's share of it beside the cornering...
  DriverInput cornering;
  setPedals(d, s, cornering);
  EXPECT_NEAR(cornering.brake, 0.6 * 10.0 / 14, 1e-6);
  d.drive_share = 0;  // ...and never less than the plan's own braking, which its profile fits inside it.
  DriverInput at_limit;
  setPedals(d, s, at_limit);
  EXPECT_NEAR(at_limit.brake, 3.0 / 14, 1e-6);
  // Outside a braking zone the same bound.
  d.planned_decel_mps2 = 0;
  d.drive_share = 0.5;
  DriverInput cruising;
  setPedals(d, s, cruising);
  EXPECT_NEAR(cruising.brake, 0.5 * 10.0 / 14, 1e-6);
}

}  // namespace
}  // namespace redline
