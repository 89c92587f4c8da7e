#include "sim/ai/wide_lift.h"

#include <gtest/gtest.h>

#include "sim/ai/car_limits.h"
#include "test_car.h"

namespace redline {
namespace {

// A racing line of one point in a 100 m left-hand bend, planned with the shipped R8's grip.
RacingLine leftBend() {
  RacingLine r;
  r.offset_m = {0};
  r.curvature = {1.0 / 100};
  r.limits = carLimits(test::shippedR8(), VehicleModel::Sim, AiDriverSettings{}.grip_margin);
  return r;
}

// A car at 20 m/s cornering at `share` of the grip the plan corners with there.
VehicleState cornering(const RacingLine& r, double share, double longitudinal_g = 0) {
  VehicleState s;
  s.forward_speed_mps = 20;
  s.lateral_accel_g = share * r.limits.lateralAccel(20) / 9.80665;
  s.longitudinal_accel_g = longitudinal_g;
  return s;
}

// `wide_m` to the right of its line (the outside of a left-hander).
LinePosition wideBy(double wide_m) {
  LinePosition at;
  at.lateral_m = -wide_m;
  return at;
}

TEST(WideLift, LiftsByHowFarWideItRunsAtTheGrip) {
  const RacingLine r = leftBend();
  const AiDriverSettings s;
  const VehicleState sliding = cornering(r, 0.95);
  const double halfway = s.wide_lift_from_m + s.wide_lift_span_m / 2;
  EXPECT_NEAR(wideLiftShare(r, s, sliding, wideBy(halfway), 20, 0, 0), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(wideLiftShare(r, s, sliding, wideBy(s.wide_lift_from_m + 2 * s.wide_lift_span_m), 20, 0, 0), 1.0);
  // Wide of the line it follows: the racing line's, joined and shifted.
  EXPECT_NEAR(wideLiftShare(r, s, sliding, wideBy(halfway + 1.5), 20, -1.0, -0.5), 0.5, 1e-9);
  // On its line, or off it on the inside, it keeps the throttle.
  EXPECT_DOUBLE_EQ(wideLiftShare(r, s, sliding, wideBy(0), 20, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(wideLiftShare(r, s, sliding, wideBy(-1.0), 20, 0, 0), 0.0);
}

TEST(WideLift, NotOffItsLineOnPurposeNorSlowNorOnAStraight) {
  RacingLine r = leftBend();
  const AiDriverSettings s;
  const LinePosition wide = wideBy(1.0);
  // Cornering under the lift's share (a pass, a yield): off its line by choice, not sliding.
  // Only the cornering counts: the throttle's share of the friction circle does not (design.md).
  EXPECT_DOUBLE_EQ(wideLiftShare(r, s, cornering(r, 0.84, 0.45), wide, 20, 0, 0), 0.0);
  // Slow: joining its line after a reset, under power.
  EXPECT_DOUBLE_EQ(wideLiftShare(r, s, cornering(r, 0.95), wide, 9, 0, 0), 0.0);
  // A straight has no outside.
  r.curvature = {0};
  EXPECT_DOUBLE_EQ(wideLiftShare(r, s, cornering(r, 0.95), wide, 20, 0, 0), 0.0);
}

}  // namespace
}  // namespace redline
