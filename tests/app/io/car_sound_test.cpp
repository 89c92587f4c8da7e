// What the synth hears of the car: the inputs from a state, and the shift and collision events
// from one tick to the next.
#include "app/io/car_sound.h"

#include <cmath>

#include <gtest/gtest.h>

namespace redline {
namespace {

VehicleState rolling(double vy, int gear) {
  VehicleState s;
  s.velocity = {0, vy, 0};
  s.gear = s.target_gear = gear;
  s.engine_rpm = 4000;
  for (WheelState& w : s.wheels) w.in_contact = true;
  return s;
}

TEST(CarSound, InputsFromTheState) {
  VehicleState s = rolling(30, 3);
  s.wheels[2].slip_ratio = -0.2;
  s.wheels[1].slip_angle_rad = 0.1;
  s.wheels[3].slip_ratio = 0.9;
  s.wheels[3].in_contact = false;  // In the air: it spins freely and does not squeal.
  const SoundInputs in = soundInputs(s, 1.5);
  EXPECT_DOUBLE_EQ(in.rpm, 4000);
  EXPECT_DOUBLE_EQ(in.load, 1.0);
  EXPECT_DOUBLE_EQ(in.slip, 0.2);
  EXPECT_DOUBLE_EQ(in.speed_mps, 30);
}

TEST(CarSound, AGearChangeIsAShiftOnce) {
  SoundEventDetector d;
  const VehicleState a = rolling(20, 2), b = rolling(20, 3);
  EXPECT_FALSE(d.tick(a, a, false).shift);
  EXPECT_TRUE(d.tick(a, b, false).shift);
  EXPECT_FALSE(d.tick(b, b, false).shift);
}

TEST(CarSound, AContactOnsetIsACollisionAtItsVelocityChange) {
  SoundEventDetector d;
  const VehicleState fast = rolling(20, 3), hit = rolling(18.5, 3), stopped = rolling(0, 3);
  EXPECT_FALSE(d.tick(fast, fast, false).impact);
  const SoundEvents e = d.tick(fast, hit, true);
  ASSERT_TRUE(e.impact);
  EXPECT_NEAR(*e.impact, 1.5 / kFullImpactMps, 1e-12);
  EXPECT_FALSE(d.tick(hit, hit, true).impact);  // Still touching: no new collision.
  EXPECT_FALSE(d.tick(hit, hit, false).impact);
  EXPECT_DOUBLE_EQ(*d.tick(fast, stopped, true).impact, 1.0);  // Clamped.
}

}  // namespace
}  // namespace redline
