#include "sim/laptime/grip_limits.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "laptime_test_car.h"

namespace redline {
namespace {

using test::roundNumberCar;

TEST(GripLimits, BankingTowardsTheInsideRaisesTheCornerSpeedAsTheTextbookSays) {
  const LapTimeCar car = roundNumberCar();
  const double r = 200, bank = units::degToRad(10);
  PathPoint p;
  p.curvature = 1 / r;       // Turning left...
  p.banking_rad = -bank;     // ...with the right (outside) edge up.
  // v² = r·g·(sin β + μ·cos β) / (cos β − μ·sin β).
  const double v = std::sqrt(r * units::kGravity * (std::sin(bank) + car.mu * std::cos(bank)) /
                             (std::cos(bank) - car.mu * std::sin(bank)));
  EXPECT_NEAR(corneringSpeedMps(car, p), v, 1e-9 * v);
  EXPECT_GT(v, std::sqrt(car.mu * units::kGravity * r));
  p.banking_rad = bank;      // Banked the wrong way: slower.
  EXPECT_LT(corneringSpeedMps(car, p), std::sqrt(car.mu * units::kGravity * r));
}

TEST(GripLimits, ACrestLowersTheCornerSpeed) {
  const LapTimeCar car = roundNumberCar();
  PathPoint p;
  p.curvature = 0.01;
  const double flat = corneringSpeedMps(car, p);
  p.vertical_curvature = -0.002;  // Over a crest the road falls away: the tires carry less.
  EXPECT_LT(corneringSpeedMps(car, p), flat);
}

TEST(GripLimits, AStraightHasNoCorneringLimitAndTheWholeEllipse) {
  const LapTimeCar car = roundNumberCar();
  const PathPoint straight;
  EXPECT_TRUE(std::isinf(corneringSpeedMps(car, straight)));
  EXPECT_DOUBLE_EQ(ellipseShare(car, straight, 50), 1.0);
}

TEST(GripLimits, TheEllipseIsEmptyAtTheCorneringLimitAndHalfwayAtHalfTheLateralGrip) {
  const LapTimeCar car = roundNumberCar();
  PathPoint p;
  p.curvature = 0.02;
  const double v = corneringSpeedMps(car, p);
  EXPECT_NEAR(ellipseShare(car, p, v), 0.0, 1e-6);
  // At a_y = a_y,max / 2 the long way keeps √(1 − ¼).
  EXPECT_NEAR(ellipseShare(car, p, v / std::sqrt(2.0)), std::sqrt(0.75), 1e-9);
}

TEST(GripLimits, TractionAndBrakingWithoutLoadTransferAreMuTimesTheLoad) {
  const LapTimeCar car = roundNumberCar();  // Drive and brakes split as the weight: both axles
  const PathPoint flat;                    // reach μ together.
  EXPECT_NEAR(tractionLimitN(car, flat, 10), car.mu * car.mass_kg * units::kGravity, 1e-6);
  EXPECT_NEAR(brakeLimitN(car, flat, 10), car.mu * car.mass_kg * units::kGravity, 1e-6);
}

TEST(GripLimits, RearDriveGainsLoadUnderPowerAndTheBrakesLoseItToTheBias) {
  LapTimeCar car = roundNumberCar();
  car.front_drive_share = 0;
  car.cg_height_m = 0.5;
  const PathPoint flat;
  const double w = car.mass_kg * units::kGravity;
  // Rear: F ≤ μ·A_r / (1 − μ·h/L).
  const double transfer = car.mu * car.cg_height_m / car.wheelbase_m;
  EXPECT_NEAR(tractionLimitN(car, flat, 0), car.mu * 0.5 * w / (1 - transfer), 1e-6);
  // Even brakes: the rear, unloaded, locks first: F ≤ μ·A_r / (0.5 + μ·h/L) < μ·W.
  EXPECT_NEAR(brakeLimitN(car, flat, 0), car.mu * 0.5 * w / (0.5 + transfer), 1e-6);
  EXPECT_LT(brakeLimitN(car, flat, 0), car.mu * w);
  car.brake_torque_Nm = 1000;  // Weak brakes: the torque limits, 1000 / 0.5 m.
  EXPECT_NEAR(brakeLimitN(car, flat, 0), 2000, 1e-9);
}

}  // namespace
}  // namespace redline
