#include "sim/laptime/wheel_drive.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "laptime_test_car.h"

namespace redline {
namespace {

// Two gears on a peaky engine: 1st pulls hardest until its rev limit, then 2nd takes over.
LapTimeCar twoGearCar() {
  LapTimeCar car = test::roundNumberCar();
  car.torque_curve = {{1000, 200}, {5000, 400}, {7000, 300}};
  car.idle_rpm = 1000;
  car.launch_rpm = 3000;
  car.limiter_rpm = car.top_gear_rpm_cap = 7000;
  car.gear_ratios = {3.0, 1.5};
  car.final_drive = 2;
  car.driveline_efficiency = 0.9;
  car.wheel_radius_m = 0.3;
  return car;
}

double rpmAt(const LapTimeCar& car, double v, int gear) {
  return v / car.wheel_radius_m * car.gear_ratios[static_cast<std::size_t>(gear - 1)] * car.final_drive /
         units::kRpmToRadPerS;
}

TEST(WheelDrive, PullIsTorqueTimesRatioAndEfficiencyOverRadius) {
  const LapTimeCar car = twoGearCar();
  const double v = 30;
  const WheelDrive d = bestGearDrive(car, v);
  ASSERT_EQ(d.gear, 1);
  const double rpm = rpmAt(car, v, 1);  // 5730 rpm: between 5000 and 7000.
  EXPECT_NEAR(d.rpm, rpm, 1e-9);
  const double torque = 400 - 100 * (rpm - 5000) / 2000;
  EXPECT_NEAR(d.force_N, torque * 3.0 * 2 * 0.9 / 0.3, 1e-6);
}

TEST(WheelDrive, FirstGearSlipsTheClutchAtLaunchRpmFromRest) {
  const LapTimeCar car = twoGearCar();
  const WheelDrive d = bestGearDrive(car, 0);
  EXPECT_EQ(d.gear, 1);
  EXPECT_DOUBLE_EQ(d.rpm, 3000);
  EXPECT_NEAR(d.force_N, 300 * 3.0 * 2 * 0.9 / 0.3, 1e-6);  // 300 N·m at 3000 rpm.
}

TEST(WheelDrive, PicksTheGearWithTheMostPullWithinTheRevLimits) {
  const LapTimeCar car = twoGearCar();
  for (double v = 0.5; v < 40; v += 0.5) {
    const WheelDrive d = bestGearDrive(car, v);
    for (int g = 1; g <= 2; ++g) {
      const double rpm = rpmAt(car, v, g);
      if (rpm > car.limiter_rpm || (g > 1 && rpm < car.idle_rpm)) continue;
      EXPECT_LE(d.rpm, car.limiter_rpm);
    }
    ASSERT_GT(d.gear, 0) << v;
    if (rpmAt(car, v, 1) > car.limiter_rpm) {
      EXPECT_EQ(d.gear, 2) << v;
    }
  }
  // Past 2nd's limit there is no drive at all.
  const double beyond = 7001 * units::kRpmToRadPerS / (1.5 * 2) * 0.3;
  EXPECT_EQ(bestGearDrive(car, beyond).gear, 0);
  EXPECT_EQ(bestGearDrive(car, beyond).force_N, 0);
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

TEST(WheelDrive, SpinInertiaIsEtaIRatioSquaredOverRadiusSquaredPlusTheWheels) {
  LapTimeCar car = twoGearCar();
  car.engine_inertia_kg_m2 = 0.2;
  car.wheels_equivalent_mass_kg = 40;
  const WheelDrive second = bestGearDrive(car, 40);  // 1st would be at 7640 rpm, past 7000.
  ASSERT_EQ(second.gear, 2);
  ASSERT_FALSE(second.clutch_slipping);
  // 0.9 × 0.2 × (1.5 × 2)² / 0.3² = 18 kg.
  EXPECT_NEAR(rotatingMassKg(car, second), 40 + 18, 1e-9);
  // From rest the clutch slips: the engine does not spin up with the wheels.
  const WheelDrive launch = bestGearDrive(car, 0);
  ASSERT_TRUE(launch.clutch_slipping);
  EXPECT_DOUBLE_EQ(rotatingMassKg(car, launch), 40);
}

}  // namespace
}  // namespace redline
