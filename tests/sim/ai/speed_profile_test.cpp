#include "sim/ai/speed_profile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sim/laptime/grip_limits.h"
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


// A left-hand circle of radius r in n points, banked `banking_rad` (left edge up).
RacingLine circleLine(double r, int n, double banking_rad) {
  RacingLine line;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * units::kPi * i / n;
    line.points.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  const auto size = static_cast<std::size_t>(n);
  line.offset_m.assign(size, 0.0);
  line.curvature.assign(size, 1 / r);
  line.step_m.assign(size, 2 * r * std::sin(units::kPi / n));
  line.banking_rad.assign(size, banking_rad);
  line.speed_mps.assign(size, 0.0);
  return line;
}

// Banked into the bend, the plan corners faster than on the flat by what the bound's grip model
// says the banking gives (speed_profile.cpp); with no banking, or none carried, it is the flat
// plan exactly.
TEST(SpeedProfile, OnABankedCircleThePlanGainsWhatTheBoundsGripModelGives) {
  const CarLimits limits = carLimits(test::shippedR8(), VehicleModel::Sim, 0.97);
  const double r = 350, phi = -10 * units::kPi / 180;  // The right (outer) edge up.
  RacingLine flat = circleLine(r, 400, 0.0), banked = circleLine(r, 400, phi);
  fillSpeedProfile(flat, limits);
  fillSpeedProfile(banked, limits);
  PathPoint p;
  p.curvature = 1 / r;
  const double bound_flat = corneringSpeedMps(limits.planning_car, p);
  p.banking_rad = phi;
  const double bound_banked = corneringSpeedMps(limits.planning_car, p);
  EXPECT_GT(bound_banked, 1.05 * bound_flat);
  EXPECT_NEAR(banked.speed_mps[100] / flat.speed_mps[100], bound_banked / bound_flat, 1e-9);
  RacingLine bare = circleLine(r, 400, 0.0);
  bare.banking_rad.clear();
  fillSpeedProfile(bare, limits);
  EXPECT_EQ(bare.speed_mps, flat.speed_mps);
}

}  // namespace
}  // namespace redline
