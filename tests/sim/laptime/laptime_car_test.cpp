#include "sim/laptime/laptime_car.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "sim/laptime/grip_limits.h"
#include "sim/laptime/laptime_solver.h"
#include "sim/laptime/wheel_drive.h"
#include "sim/tire/brush_tire.h"
#include "sim/scenarios/skidpad.h"
#include "test_car.h"
#include "laptime_test_car.h"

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

namespace redline {
namespace {

// The R8 on a 20 km level straight from rest: it leaves at its rear axle's traction limit (1st
// gear's pull, 17 kN, is more than the rear tires hold) and ends at the speed where its pull
// meets drag and rolling resistance.
TEST(LapTimeCar, TheR8LeavesAtItsTractionLimitAndEndsAtItsFlatTopSpeed) {
  const LapTimeCar car = lapTimeCarFor(test::shippedR8(), VehicleModel::Sim);
  LapPath straight;
  straight.curvature.assign(20001, 0.0);
  straight.step_m.assign(20001, 1.0);
  straight.closed = false;
  const Result<LapTimeResult> run = simulateLap(straight, car);
  ASSERT_TRUE(run) << run.error().message();
  const LapTimeResult& r = run.value();
  const double launch = (tractionLimitN(car, PathPoint{}, 0) - rollingResistanceN(car, 0)) / car.mass_kg;
  EXPECT_LT(tractionLimitN(car, PathPoint{}, 0), bestGearDrive(car, 0).force_N);
  EXPECT_NEAR(r.speed_mps[1] * r.speed_mps[1] / 2, launch, 0.002 * launch);
  EXPECT_EQ(r.limit[1], SpeedLimit::Traction);
  const TopSpeed top = flatTopSpeed(car);
  EXPECT_FALSE(top.rev_limited);
  EXPECT_NEAR(r.max_speed_mps, top.speed_mps, 0.001 * top.speed_mps);
  // Where it ends, pull and resistance balance in 6th.
  EXPECT_EQ(bestGearDrive(car, top.speed_mps).gear, 6);
  EXPECT_NEAR(bestGearDrive(car, top.speed_mps).force_N,
              car.dragN(top.speed_mps) + rollingResistanceN(car, top.speed_mps), 1.0);
}


TEST(LapTimeCar, TheR8sRollStiffnessIsSplitAsItsCarFileSays) {
  const CarSettings& r8 = test::shippedR8();
  const LapTimeCar c = lapTimeCarFor(r8, VehicleModel::Sim);
  // The car file: "Anti-roll bars put 52% of the roll stiffness at the front".
  EXPECT_NEAR(c.roll_stiffness_front_share, 0.52, 0.005);
  EXPECT_DOUBLE_EQ(c.track_front_m, r8.chassis.track_front_m);
  EXPECT_DOUBLE_EQ(c.front_tire.load_sensitivity, r8.front_tire.load_sensitivity);
  EXPECT_DOUBLE_EQ(c.rear_tire.nominal_load_N, r8.rear_tire.nominal_load_N);
}

// The bound's steady cornering on `test skidpad`'s 45.72 m circle against the sim car's own run
// of it. The bound is the car's tires at their loads (lateral transfer split by roll stiffness,
// load sensitivity, the weaker axle, the slip angle's share of the force), the drive that holds
// the speed taking load off the front and using the driven wheels' friction, and the rear
// limited-slip differential pushing the inner rear wheel harder (a yaw moment the front must
// answer); the sim's car also loses what the bound leaves out, the two front tires peaking at
// different slip angles while they share one (docs/design.md, "The lap-time bound").
// Measured: bound 0.948 g (0.965 with the differential open, 0.993 without the drive either),
// car 0.941 g (0.8 %); the point mass at μ = 1.092 was 16 % above.
TEST(LapTimeCar, TheR8sBoundOnTheSkidpadIsJustAboveWhatTheSimsCarHolds) {
  const CarSettings& r8 = test::shippedR8();
  const LapTimeCar c = lapTimeCarFor(r8, VehicleModel::Sim);
  const Result<LapTimeResult> lap = simulateLap(test::circlePath(kSkidpadRadiusM), c);
  ASSERT_TRUE(lap);
  const double v = lap.value().min_speed_mps;
  const double bound_g = v * v / kSkidpadRadiusM / units::kGravity;
  const double car_g = runSkidpad(r8, ScenarioOptions{}).lateral_g;
  EXPECT_GT(bound_g, car_g);  // A bound.
  EXPECT_LT(bound_g, 1.02 * car_g);
  // The differential's part: with the rear open the bound is higher, by its yaw moment's cost.
  LapTimeCar open = c;
  open.rear_diff = LimitedSlipSettings{};
  PathPoint p;
  p.curvature = 1 / kSkidpadRadiusM;
  EXPECT_GT(corneringSpeedMps(open, p), 1.005 * corneringSpeedMps(c, p));
  EXPECT_LT(bound_g, 0.95 * c.mu);  // Well below the point mass at the static μ.
}


// The classic model corners up to its friction step's drop_above_g (0.9 g), where an axle falls
// to its sliding μ: its tires (grip_mu 1.0, less with the load they carry) would hold more.
TEST(LapTimeCar, TheClassicBoundOnTheSkidpadIsItsFrictionStepJustAboveWhatItsCarHolds) {
  const CarSettings& r8 = test::shippedR8();
  const LapTimeCar c = lapTimeCarFor(r8, VehicleModel::Classic);
  const Result<LapTimeResult> lap = simulateLap(test::circlePath(kSkidpadRadiusM), c);
  ASSERT_TRUE(lap);
  const double v = lap.value().min_speed_mps;
  const double bound_g = v * v / kSkidpadRadiusM / units::kGravity;
  ScenarioOptions classic;
  classic.model = VehicleModel::Classic;
  const double car_g = runSkidpad(r8, classic).lateral_g;
  PathPoint p;
  p.curvature = 1 / kSkidpadRadiusM;
  const double corner = corneringSpeedMps(c, p);
  EXPECT_NEAR(corner * corner / kSkidpadRadiusM / units::kGravity, r8.classic.friction_front.drop_above_g, 1e-9);
  // On the circle the lap settles a little below, where the grip left holds the speed against
  // drag and rolling resistance.
  EXPECT_LT(bound_g, r8.classic.friction_front.drop_above_g);
  EXPECT_GT(bound_g, car_g);
  EXPECT_LT(bound_g, 1.03 * car_g);
}

}  // namespace
}  // namespace redline
