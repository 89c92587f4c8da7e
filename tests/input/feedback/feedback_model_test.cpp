#include "input/feedback/feedback_model.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace redline {
namespace {

constexpr double kDt = 1.0 / 240.0;

VehicleState cruising(double forward_mps = 30.0) {
  VehicleState s;
  s.forward_speed_mps = forward_mps;
  for (WheelState& w : s.wheels) {
    w.in_contact = true;
    w.load_N = 4000;
    w.suspension_length_m = 0.3;
  }
  return s;
}

FeedbackSettings only(double FeedbackSettings::*strength) {
  FeedbackSettings s;
  s.lateral_strength = s.aligning_strength = s.throttle_strength = s.collision_strength = s.rumble_strength = 0;
  s.*strength = 1.0;
  return s;
}

TEST(FeedbackModel, SteeringForceOpposesTheCarsLateralAccelerationAsInTheReport) {
  // Turning right: the car accelerates to the right, the driver is thrown left, the force
  // pushes the wheel left (negative).
  FeedbackModel m(only(&FeedbackSettings::lateral_strength));
  VehicleState s = cruising();
  s.lateral_accel_g = 0.75;
  EXPECT_NEAR(m.update(s, false, kDt).steer, -0.5, 1e-12);
  s.lateral_accel_g = -0.75;
  EXPECT_NEAR(m.update(s, false, kDt).steer, 0.5, 1e-12);
}

TEST(FeedbackModel, ThrottleForceResistsAcceleration) {
  FeedbackModel m(only(&FeedbackSettings::throttle_strength));
  VehicleState s = cruising();
  s.longitudinal_accel_g = 0.3;
  EXPECT_NEAR(m.update(s, false, kDt).throttle, -0.2, 1e-12);
  s.longitudinal_accel_g = -1.2;  // Braking pulls the pedal forward.
  EXPECT_NEAR(m.update(s, false, kDt).throttle, 0.8, 1e-12);
}

TEST(FeedbackModel, AligningTorqueCentresRisesToItsPeakAndGoesLightPastIt) {
  FeedbackSettings fs = only(&FeedbackSettings::aligning_strength);
  FeedbackModel m(fs);
  VehicleState s = cruising();
  auto at = [&](double alpha) {
    s.wheels[0].slip_angle_rad = s.wheels[1].slip_angle_rad = alpha;
    return m.update(s, false, kDt).steer;
  };
  const double small = at(0.03), peak = at(fs.peak_slip_angle_rad), sliding = at(0.4);
  EXPECT_LT(small, 0);  // Fronts pushed right: torque back to the left.
  EXPECT_NEAR(peak, -1.0, 1e-12);
  EXPECT_LT(peak, small);
  EXPECT_GT(sliding, 0.5 * peak);  // Far past the peak the wheel goes light.
  EXPECT_GT(at(-0.03), 0);
  s.wheels[0].in_contact = s.wheels[1].in_contact = false;  // Airborne: nothing.
  EXPECT_EQ(at(0.1), 0.0);
}

TEST(FeedbackModel, ContactOnsetGivesAJoltAlongTheImpulseThatDecays) {
  FeedbackModel m(only(&FeedbackSettings::collision_strength));
  VehicleState s = cruising();
  m.update(s, false, kDt);
  s.lateral_speed_mps = -0.5;   // Hit on the right: pushed left by 0.5 m/s in one tick.
  s.forward_speed_mps -= 2.0;   // And slowed by 2 m/s.
  const FeedbackForces first = m.update(s, true, kDt);
  EXPECT_NEAR(first.steer, -0.5, 1e-12);
  EXPECT_NEAR(first.throttle, -1.0, 1e-12);
  EXPECT_GT(first.rumble, 0.9);
  // Staying in contact is no new jolt: it decays with jolt_decay_s.
  double steer = first.steer;
  for (int i = 0; i < 48; ++i) steer = m.update(s, true, kDt).steer;  // 0.2 s
  EXPECT_NEAR(steer, -0.5 * std::exp(-0.2 / 0.08), 1e-6);
}

TEST(FeedbackModel, RoughRoadRumblesAndASmoothOneDoesNot) {
  FeedbackModel smooth(only(&FeedbackSettings::rumble_strength));
  FeedbackModel rough(only(&FeedbackSettings::rumble_strength));
  VehicleState s = cruising(20.0);
  double smooth_peak = 0, rough_peak = 0;
  for (int i = 0; i < 240; ++i) {
    smooth_peak = std::max(smooth_peak, std::abs(smooth.update(s, false, kDt).steer));
    VehicleState k = s;  // A kerb: 1 cm bumps every 2 ticks on the front wheels.
    k.wheels[0].suspension_length_m += (i / 2) % 2 == 0 ? 0.01 : 0.0;
    rough_peak = std::max(rough_peak, std::abs(rough.update(k, false, kDt).steer));
  }
  EXPECT_EQ(smooth_peak, 0.0);
  EXPECT_GT(rough_peak, 0.5);
  EXPECT_GT(rough.forces().rumble, 0.5);
}

TEST(FeedbackModel, GainScalesAndTheOutputIsClamped) {
  FeedbackSettings fs = only(&FeedbackSettings::lateral_strength);
  fs.gain = 0.5;
  FeedbackModel half(fs);
  VehicleState s = cruising();
  s.lateral_accel_g = 0.75;
  EXPECT_NEAR(half.update(s, false, kDt).steer, -0.25, 1e-12);
  fs.gain = 2.0;
  FeedbackModel strong(fs);
  s.lateral_accel_g = 3.0;
  EXPECT_EQ(strong.update(s, false, kDt).steer, -1.0);
  s.lateral_accel_g = std::nan("");
  EXPECT_EQ(strong.update(s, false, kDt).steer, 0.0);
}

}  // namespace
}  // namespace redline
