#include "sim/laptime/grip_limits.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "laptime_test_car.h"
#include "sim/tire/brush_tire.h"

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


TEST(GripLimits, AConstantMuTireCornersAtRootMuGRWhateverTheLoadTransfer) {
  LapTimeCar car = roundNumberCar();
  PathPoint p;
  const double r = 80;
  p.curvature = 1 / r;
  const double v = std::sqrt(car.mu * units::kGravity * r);
  for (const double h : {0.0, 0.5, 2.0}) {  // 2 m: each inner wheel lifts, the outer takes all.
    car.cg_height_m = h;
    EXPECT_NEAR(corneringSpeedMps(car, p), v, 1e-9 * v) << "h " << h;
  }
  car.cg_height_m = 2.0;
  const WheelLoads w = wheelLoads(car, p, v, car.mu * units::kGravity);
  EXPECT_DOUBLE_EQ(w.front_inner_N, 0.0);
  EXPECT_NEAR(w.front_outer_N, 0.5 * car.mass_kg * units::kGravity, 1e-9);
}

// A symmetric car (half the weight, half the roll stiffness on each axle, one track) on tires of
// μ(F) = μ₀·(1 − s·(F/F₀ − 1)). Each axle carries W = m·g/2 and moves ΔF = c·a to its outer
// wheel, c = ½·m·h/t, so its most is
//   P(a) = Σ μ(F)·F over F = W/2 ± ΔF = μ₀·(1 + s)·W − μ₀·s/F₀·(W²/2 + 2·c²·a²)
// and it holds its half of the cornering force, ½·m·a, up to the root of
//   2·μ₀·s·c²/F₀ · a² + ½·m·a − μ₀·W·(1 + s − s·W/(2·F₀)) = 0.
TEST(GripLimits, LoadSensitiveTiresLoseTheGripTheLateralTransferTakesAsTheTireLawSays) {
  LapTimeCar car = roundNumberCar();
  TireSettings tire;
  tire.peak_mu = 1.5;
  tire.slide_mu = 1.2;
  tire.nominal_load_N = 2500;
  tire.load_sensitivity = 0.2;
  car.front_tire = car.rear_tire = tire;
  PathPoint p;
  p.curvature = 1 / 80.0;
  const double m = car.mass_kg, W = 0.5 * m * units::kGravity, mu = tire.peak_mu, s = tire.load_sensitivity;
  const double F0 = tire.nominal_load_N;

  car.cg_height_m = 0;  // No transfer: each wheel at W/2, μ(W/2) of the weight.
  const double static_mu = peakMu(tire, W / 2);
  EXPECT_NEAR(lateralLimitMps2(car, p, 30), static_mu * units::kGravity, 1e-9);

  car.cg_height_m = 0.5;
  const double c = 0.5 * m * car.cg_height_m / car.track_front_m;
  const double qa = 2 * mu * s * c * c / F0, qb = 0.5 * m, qc = -mu * W * (1 + s - s * W / (2 * F0));
  const double a = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  EXPECT_NEAR(lateralLimitMps2(car, p, 30), a, 1e-9 * a);
  EXPECT_LT(a, 0.97 * static_mu * units::kGravity);  // The transfer costs real grip here.
  EXPECT_NEAR(corneringSpeedMps(car, p), std::sqrt(a * 80), 1e-9 * std::sqrt(a * 80));
}

TEST(GripLimits, TheAxleWithLessThanItsShareOfTheDownforceRunsOutFirst) {
  LapTimeCar car = roundNumberCar();
  car.lift_area_m2 = 2;
  car.downforce_front_share = 0.3;  // Half the weight, 30 % of the downforce on the front.
  const PathPoint p;
  const double v = 60;
  // The front holds μ·(½·m·g + 0.3·D) for its ½·m·a.
  const double front = car.mu * (0.5 * car.mass_kg * units::kGravity + 0.3 * car.downforceN(v)) / (0.5 * car.mass_kg);
  EXPECT_NEAR(lateralLimitMps2(car, p, v), front, 1e-9 * front);
  EXPECT_LT(front, car.mu * (car.mass_kg * units::kGravity + car.downforceN(v)) / car.mass_kg);
}


// One tire law on all four wheels, carrying its nominal load (Cα = C·Fz there) with no transfer:
// at u of the grip each wheel runs at tan α = (1 − ∛(1 − u))·3μ/C, and its force u·μ·Fz leans
// back by sin α.
TEST(GripLimits, SlippingTiresDragByTheirForceTimesTheSineOfTheirSlipAngle) {
  LapTimeCar car = roundNumberCar();
  PathPoint p;
  p.curvature = 1 / 80.0;
  EXPECT_DOUBLE_EQ(slipDragN(car, p, 20), 0.0);  // This car's tires do not slip.
  car.tires_slip = true;
  TireSettings tire = constantMuTire(car.mu);
  tire.nominal_load_N = 0.25 * car.mass_kg * units::kGravity;
  tire.cornering_stiffness_per_load = 16;
  car.front_tire = car.rear_tire = tire;
  EXPECT_DOUBLE_EQ(slipDragN(car, PathPoint{}, 20), 0.0);  // Nothing to corner.
  const double u = 0.5, v = std::sqrt(u * car.mu * units::kGravity * 80);
  const double tan_alpha = (1 - std::cbrt(1 - u)) * 3 * car.mu / 16;
  const double drag = u * car.mu * car.mass_kg * units::kGravity * std::sin(std::atan(tan_alpha));
  EXPECT_NEAR(slipDragN(car, p, v), drag, 1e-9 * drag);
  EXPECT_GT(slipDragN(car, p, 1.2 * v), slipDragN(car, p, v));  // Nearer the limit, more.
  // At the peak every wheel runs at tan α* = 3μ/C: cos α* of its force turns the car.
  const double cos_peak = 1 / std::sqrt(1 + std::pow(3 * car.mu / 16, 2));
  EXPECT_NEAR(lateralLimitMps2(car, p, v), car.mu * units::kGravity * cos_peak, 1e-9);
}

}  // namespace
}  // namespace redline
