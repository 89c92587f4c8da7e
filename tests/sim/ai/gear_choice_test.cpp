#include "sim/ai/gear_choice.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "test_car.h"

namespace redline {
namespace {

// The road speed at which gear g (1-based) turns the engine at rpm.
double speedAt(const CarLimits& l, int g, double rpm) {
  return rpm * units::kRpmToRadPerS / l.overall_ratios[static_cast<std::size_t>(g - 1)] * l.wheel_radius_m;
}

VehicleState inGear(int gear, double speed_mps) {
  VehicleState s;
  s.gear = gear;
  s.target_gear = gear;
  s.forward_speed_mps = speed_mps;
  return s;
}

TEST(GearChoice, OffTheGridIntoFirst) {
  const CarLimits l = carLimits(test::shippedR8(), VehicleModel::Sim, 0.97);
  EXPECT_EQ(chooseGear(l, inGear(0, 0), 500), GearRequest::Up);
}

TEST(GearChoice, UpPastTheUpshiftPointAndNotBefore) {
  const CarLimits l = carLimits(test::shippedR8(), VehicleModel::Sim, 0.97);
  EXPECT_EQ(chooseGear(l, inGear(3, speedAt(l, 3, l.upshift_rpm + 50)), 500), GearRequest::Up);
  EXPECT_EQ(chooseGear(l, inGear(3, speedAt(l, 3, l.upshift_rpm - 50)), 500), GearRequest::None);
}

// Braking: down as soon as the gear below turns the engine under the upshift point less the
// margin, not before (it would over-rev, or shift straight back up).
TEST(GearChoice, DownWhileBrakingAsSoonAsTheGearBelowFits) {
  const CarLimits l = carLimits(test::shippedR8(), VehicleModel::Sim, 0.97);
  EXPECT_EQ(chooseGear(l, inGear(5, speedAt(l, 4, l.upshift_rpm - 450)), 500), GearRequest::None);
  EXPECT_EQ(chooseGear(l, inGear(5, speedAt(l, 4, l.upshift_rpm - 550)), 500), GearRequest::Down);
  VehicleState shifting = inGear(5, speedAt(l, 4, l.upshift_rpm - 550));
  shifting.shifting = true;
  EXPECT_EQ(chooseGear(l, shifting, 500), GearRequest::None) << "one change at a time";
}

TEST(GearChoice, NoRequestWithoutGearsInThePlan) {
  const CarLimits l = carLimits(test::shippedR8(), VehicleModel::Classic, 0.97);
  ASSERT_TRUE(l.overall_ratios.empty());
  EXPECT_EQ(chooseGear(l, inGear(3, 10), 500), GearRequest::None);
}

}  // namespace
}  // namespace redline
