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
  // At the peak every wheel runs at tan α* = 3μ/C: cos α* of its force turns the car, of what
  // the friction circle leaves it beside the drive that pays the drag, a quarter F/4 on each
  // wheel (half the drive at each axle): a = μ·g·cos α*·√(1 − (F/4 / P)²), P = μ·m·g/4.
  const double cos_peak = 1 / std::sqrt(1 + std::pow(3 * car.mu / 16, 2));
  const double a = lateralLimitMps2(car, p, v);
  const double drive = slipDragN(car, p, std::sqrt(a * 80));  // At the limit, this car has no drag.
  const double wheel_peak = car.mu * car.mass_kg * units::kGravity / 4;
  const double share = std::sqrt(1 - std::pow(drive / 4 / wheel_peak, 2));
  EXPECT_NEAR(a, car.mu * units::kGravity * cos_peak * share, 1e-9);
  EXPECT_LT(share, 0.999);  // The drive's share of the circle is there to see.
}

// A limited-slip rear differential in a steady corner, by hand. The round-number car (μ 1.5 at
// every load, half its weight on each axle, the centre of mass on the road) driven at the rear
// against 2 m² of drag at 20 m/s, F = ½·1.25·2·20² = 500 N, with preload 100 N·m and lock 0.25
// at r = 0.5 m: the inner wheel pushes ΔF = (100 + 0.25 × 500 × 0.5)/0.5 = 325 N harder than the
// outer (the tires' stiffness would take far more to keep the pair turning together), a moment
// M = ΔF·t/2 = 260 N·m turning the car out of the corner. The front must then give
// w·m·a + M/L of its μ·w·m·g, so a = μ·g − M/(w·m·L): 0.208 m/s² less than without the diff.
TEST(GripLimits, ALimitedSlipDiffsYawMomentCostsTheFrontWhatTheYawBalanceSays) {
  LapTimeCar car = roundNumberCar();
  car.front_drive_share = 0;
  car.rear_tire = constantMuTire(2.0);  // So that the front, not the driven rear, runs out first.
  car.drag_area_m2 = 2;
  car.rear_wheel_radius_m = car.front_wheel_radius_m = 0.5;
  const PathPoint p;
  const double v = 20, g = units::kGravity;
  const double open = lateralLimitMps2(car, p, v);
  EXPECT_NEAR(open, car.mu * g, 1e-9);  // Open: the front holds μ·g; the rear has room for its Fx.
  car.rear_diff.preload_Nm = 100;
  car.rear_diff.lock_drive = 0.25;
  const double drive = car.dragN(v);
  ASSERT_NEAR(drive, 500, 1e-9);
  const double push = (100 + 0.25 * drive * 0.5) / 0.5, moment = push * car.track_rear_m / 2;
  const double expected = car.mu * g - moment / (0.5 * car.mass_kg * car.wheelbase_m);
  EXPECT_NEAR(lateralLimitMps2(car, p, v), expected, 1e-9 * expected);
  EXPECT_LT(lateralLimitMps2(car, p, v), open);  // Its sign: an understeering moment.
  // Holding its speed the axle drives, so the overrun's lock plays no part.
  car.rear_diff.lock_coast = 0.45;
  EXPECT_NEAR(lateralLimitMps2(car, p, v), expected, 1e-9 * expected);
}

}  // namespace
}  // namespace redline
