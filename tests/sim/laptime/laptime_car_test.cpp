#include "sim/laptime/laptime_car.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "sim/tire/brush_tire.h"
#include "test_car.h"

namespace redline {
namespace {

TEST(LapTimeCar, TheR8sValuesComeFromItsCarFile) {
  const CarSettings& r8 = test::shippedR8();
  const LapTimeCar c = lapTimeCarFor(r8, VehicleModel::Sim);
  EXPECT_DOUBLE_EQ(c.mass_kg, r8.chassis.mass_kg + r8.chassis.driver_mass_kg);
  EXPECT_DOUBLE_EQ(c.drag_area_m2, r8.aero.drag_coefficient * r8.aero.frontal_area_m2);
  EXPECT_DOUBLE_EQ(c.lift_area_m2, r8.aero.downforce_coefficient * r8.aero.frontal_area_m2);
  EXPECT_DOUBLE_EQ(c.downforce_front_share, r8.sim.downforce_front_fraction);
  EXPECT_DOUBLE_EQ(c.front_drive_share, r8.drivetrain.front_drive_fraction);
  EXPECT_DOUBLE_EQ(c.wheel_radius_m, r8.rear_wheel.rolling_radius_m);
  EXPECT_EQ(c.gear_ratios, r8.gearbox.forward_ratios);
  EXPECT_EQ(c.torque_curve.size(), r8.engine.torque_curve.size());
  // μ: each axle's brush-tire peak at its static wheel load, weighted by those loads. With the
  // driver aboard each wheel carries more than the nominal load, so μ sits below peak_mu.
  const double w = c.mass_kg * units::kGravity, f = r8.chassis.front_weight_fraction;
  const double mu = f * peakMu(r8.front_tire, f * w / 2) + (1 - f) * peakMu(r8.rear_tire, (1 - f) * w / 2);
  EXPECT_DOUBLE_EQ(c.mu, mu);
  EXPECT_LT(c.mu, r8.front_tire.peak_mu);
  EXPECT_GT(c.mu, 0.95 * r8.front_tire.peak_mu);
  EXPECT_TRUE(checkLapTimeCar(c));
}

TEST(LapTimeCar, TheClassicModelUsesEquationOneAndItsFrictionStep) {
  const CarSettings& r8 = test::shippedR8();
  const LapTimeCar c = lapTimeCarFor(r8, VehicleModel::Classic);
  ASSERT_EQ(r8.engine.torque_source, TorqueSource::Equation1);
  EXPECT_DOUBLE_EQ(c.torque_curve.front().rpm, r8.engine.idle_rpm);
  EXPECT_DOUBLE_EQ(c.torque_curve.back().rpm, r8.engine.limiter_rpm);
  EXPECT_NEAR(c.torque_curve.front().torque_Nm, -0.000003 * 1e6 + 0.04 * 1000 + 300, 1e-9);
  EXPECT_DOUBLE_EQ(c.mu, 0.9);  // drop_above_g: the classic car slides above 0.9 g.
  EXPECT_DOUBLE_EQ(c.downforce_front_share, r8.chassis.front_weight_fraction);
  EXPECT_TRUE(checkLapTimeCar(c));
}

TEST(LapTimeCar, BadValuesNameTheirField) {
  LapTimeCar c = lapTimeCarFor(test::shippedR8(), VehicleModel::Sim);
  c.brake_front_bias = 1.5;
  const Result<bool> bad = checkLapTimeCar(c);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message().find("brake_front_bias"), std::string::npos);
}

}  // namespace
}  // namespace redline
