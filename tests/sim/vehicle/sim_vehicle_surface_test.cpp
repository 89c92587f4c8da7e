// The sim model off the road: grass and gravel take grip and add rolling drag, by the surface
// under each wheel (sim/world/surface.h).

#include <gtest/gtest.h>

#include <cstdio>

#include "core/units.h"
#include "sim/drive_helpers.h"
#include "sim/scenarios/proving_ground_rig.h"
#include "sim/scenarios/skidpad.h"
#include "test_car.h"

namespace redline {
namespace {

// Coasting in neutral from 20 m/s for 2 s: the average deceleration (m/s²).
double coastingDecelerationMps2(Surface surface) {
  ProvingGroundRig rig(test::shippedR8(), {.model = VehicleModel::Sim, .surface = surface});
  rig.settle();
  test::accelerateTo(rig, 20);
  DriverInput lift;
  lift.gear = GearRequest::Neutral;
  rig.step(lift);
  lift.gear = GearRequest::None;
  const double v0 = rig.state().forward_speed_mps;
  const double t0 = rig.time();
  test::runFor(rig, 2.0, lift);
  return (v0 - rig.state().forward_speed_mps) / (rig.time() - t0);
}

TEST(SimVehicleSurface, GravelSlowsACoastingCarByItsRollingResistance) {
  const double asphalt = coastingDecelerationMps2(Surface::Asphalt);
  const double gravel = coastingDecelerationMps2(Surface::Gravel);
  // Rolling resistance c·Fz at every wheel, ΣFz = m·g: the gravel's added c takes c·m·g more
  // force, which slows the body and the four wheels' spin together, m + ΣI/r² in all.
  const CarSettings car = test::shippedR8();
  const double m = car.chassis.totalMassKg();
  const double spin = 2 * car.front_wheel.inertia_kg_m2 / (car.front_wheel.rolling_radius_m * car.front_wheel.rolling_radius_m) +
                      2 * car.rear_wheel.inertia_kg_m2 / (car.rear_wheel.rolling_radius_m * car.rear_wheel.rolling_radius_m);
  const double c = surfaceSettings(Surface::Gravel).added_rolling_resistance;
  const double expected = c * units::kGravity * m / (m + spin);
  std::printf("coasting from 20 m/s: asphalt %.3f, gravel %.3f m/s^2; added %.3f, c*g*m/(m+sum I/r^2) %.3f\n",
              asphalt, gravel, gravel - asphalt, expected);
  EXPECT_NEAR(gravel - asphalt, expected, 0.02 * expected);
}

// Grass's lateral grip on the 300 ft circle as a share of asphalt's. With the tires' load
// sensitivity and the downforce taken out, each tire's limit is μ·Fz at any speed and any load
// transfer, so the share is the grip factor, less what the driven tires spend on the grass's
// rolling drag (the friction ellipse). With them, the slower car on grass transfers less load
// and so loses less of its μ to load sensitivity: its share is a little above the factor.
double grassShareOfAsphalt(const CarSettings& car) {
  const double asphalt = runSkidpad(car, {.model = VehicleModel::Sim}).lateral_g;
  const double grass = runSkidpad(car, {.model = VehicleModel::Sim, .surface = Surface::Grass}).lateral_g;
  std::printf("skidpad: asphalt %.3f g, grass %.3f g; share %.3f, grip factor %.3f\n", asphalt, grass,
              grass / asphalt, surfaceSettings(Surface::Grass).grip_factor);
  return grass / asphalt;
}

TEST(SimVehicleSurface, GrassGripIsItsFactorOfAsphaltsOnTheSkidpad) {
  CarSettings car = test::shippedR8();
  car.front_tire.load_sensitivity = 0;
  car.rear_tire.load_sensitivity = 0;
  car.aero.downforce_coefficient = 0;
  const double factor = surfaceSettings(Surface::Grass).grip_factor;
  const double share = grassShareOfAsphalt(car);
  EXPECT_LT(share, factor * 1.01);
  EXPECT_GT(share, factor * 0.95);
  // The shipped car: above the factor by its load sensitivity, not by much.
  const double shipped = grassShareOfAsphalt(test::shippedR8());
  EXPECT_GT(shipped, factor);
  EXPECT_LT(shipped, factor * 1.10);
}

}  // namespace
}  // namespace redline
