#include "sim/ai/speed_profile.h"

#include <gtest/gtest.h>

#include "sim/ai/racing_line.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

// The race field plans one line per wall margin and copies it for another grip share
// (race_field.cpp): that holds only while the speed profile overwrites every speed from the
// geometry alone. A line copied from one profiled at another grip, then profiled again, must be
// the line planned afresh, speed for speed (exact: the same arithmetic on the same inputs).
TEST(SpeedProfile, RefilledCopyEqualsALinePlannedAfresh) {
  const Track& track = test::shortLoop();
  const CarSettings car = test::shippedR8();
  RacingLine pro = computeRacingLine(track.centerline, 2.4);
  fillSpeedProfile(pro, carLimits(car, VehicleModel::Sim, 0.88));

  RacingLine copied = pro;
  fillSpeedProfile(copied, carLimits(car, VehicleModel::Sim, 0.70));
  RacingLine fresh = computeRacingLine(track.centerline, 2.4);
  fillSpeedProfile(fresh, carLimits(car, VehicleModel::Sim, 0.70));

  EXPECT_EQ(copied.points.size(), fresh.points.size());
  EXPECT_EQ(copied.offset_m, fresh.offset_m);
  EXPECT_EQ(copied.curvature, fresh.curvature);
  EXPECT_EQ(copied.step_m, fresh.step_m);
  EXPECT_EQ(copied.speed_mps, fresh.speed_mps);
  // And the grip does change the speeds, so the comparison above is not of two pro profiles.
  EXPECT_NE(copied.speed_mps, pro.speed_mps);
}

}  // namespace
}  // namespace redline
