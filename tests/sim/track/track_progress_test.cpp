#include "sim/track/track_progress.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sim/race/track_limits.h"
#include "sim/track/spline.h"

namespace redline {
namespace {

constexpr double kDt = 1.0 / 240;

// A long, narrow loop whose straights run 40 m apart, 28 m kerb to kerb: the far side is always
// close, and the 20 m hairpins at its ends turn it round.
Centerline hairpinLoop() {
  const std::vector<Vec3> controls{{0, 0, 0},     {400, 0, 0},  {800, 0, 0},  {840, 20, 0},
                                   {800, 40, 0},  {400, 40, 0}, {0, 40, 0},   {-40, 20, 0}};
  return Centerline(resampleClosed(sampleClosedSpline(controls, 64), 1000), 6);
}

// Drives `progress` along the centerline from point `from` by `points` points (negative:
// backwards) at `speed` m/s, `lateral` m left of the centre. `max_error`: the largest distance
// (in points) between the point found and the one the car was really at.
void drive(TrackProgress& progress, const Centerline& line, double from, double points, double speed,
           double& time, double lateral = 0, int* max_error = nullptr) {
  const double spacing = line.length() / line.size();
  const double per_tick = speed * kDt / spacing * (points < 0 ? -1 : 1);
  const int ticks = static_cast<int>(std::fabs(points / per_tick));
  for (int t = 1; t <= ticks; ++t) {
    const double u = from + per_tick * t;
    const int i = static_cast<int>(std::floor(u));
    const double f = u - i;
    const CenterlinePoint& a = line[i];
    const CenterlinePoint& b = line[i + 1];
    const Vec3 p{a.position.x + (b.position.x - a.position.x) * f + a.left.x * lateral,
                 a.position.y + (b.position.y - a.position.y) * f + a.left.y * lateral, 0};
    const double dir = points < 0 ? -speed : speed;
    time += kDt;
    progress.update(p, {a.tangent.x * dir, a.tangent.y * dir, 0}, time, kDt);
    if (max_error) *max_error = std::max(*max_error, std::abs(line.delta(i, progress.index())));
  }
}

}  // namespace

TEST(TrackProgress, CountsLapsDrivenForwardsWithSectorTimes) {
  const Centerline line = hairpinLoop();
  TrackProgress p(line, ProgressSettings{}, line[0].position, 0.0);
  double t = 0;
  drive(p, line, 0, 2000.5, 50, t);
  ASSERT_EQ(p.lapsCompleted(), 2);
  const double lap = line.length() / 50;
  EXPECT_NEAR(p.laps()[0].time_s, lap, 0.05);
  EXPECT_NEAR(p.laps()[1].time_s, lap, 0.05);
  ASSERT_EQ(p.laps()[1].sector_times_s.size(), 3u);
  EXPECT_NEAR(p.laps()[1].sector_times_s[0] + p.laps()[1].sector_times_s[1] +
                  p.laps()[1].sector_times_s[2], p.laps()[1].time_s, 1e-9);
  EXPECT_FALSE(p.wrongWay());
  EXPECT_NEAR(p.distanceTravelledM(), 2 * line.length(), 0.01 * line.length());
}

TEST(TrackProgress, AtThreeHundredKmHTheNearestPointNeverJumpsToTheFarSide) {
  const Centerline line = hairpinLoop();
  TrackProgress p(line, ProgressSettings{}, line[0].position, 0.0);
  double t = 0;
  int max_error = 0;
  // On the edge of the road nearest the other straight, ~500 points away along the lap.
  drive(p, line, 0, 1000, 300 / 3.6, t, 4.5, &max_error);
  EXPECT_LE(max_error, 6);
  EXPECT_EQ(p.lapsCompleted(), 1);
}

TEST(TrackProgress, DrivingTheLapBackwardsRaisesWrongWayAndCountsNoLap) {
  const Centerline line = hairpinLoop();
  TrackProgress p(line, ProgressSettings{}, line[0].position, 0.0);
  double t = 0;
  drive(p, line, 0, -1100, 40, t);
  EXPECT_TRUE(p.wrongWay());
  EXPECT_EQ(p.wrongWayEvents(), 1);
  EXPECT_EQ(p.lapsCompleted(), 0);
  // Turning round clears it after a moment.
  drive(p, line, 1000 - 100, 50, 20, t);
  EXPECT_FALSE(p.wrongWay());
}

TEST(TrackProgress, AWiggleIsNotWrongWay) {
  const Centerline line = hairpinLoop();
  TrackProgress p(line, ProgressSettings{}, line[100].position, 0.0);
  double t = 0;
  drive(p, line, 100, -5, 10, t);  // Half a second backwards.
  drive(p, line, 95, 30, 10, t);
  EXPECT_EQ(p.wrongWayEvents(), 0);
}

TEST(TrackProgress, ACutAcrossTheInfieldCountsNoLap) {
  const Centerline line = hairpinLoop();
  TrackProgress p(line, ProgressSettings{}, line[0].position, 0.0);
  double t = 0;
  drive(p, line, 0, 150, 50, t);        // Down the first straight...
  drive(p, line, 850, 150.5, 50, t);    // ...across to the other straight, and on to the line.
  EXPECT_EQ(p.lapsCompleted(), 0);
  drive(p, line, 0.5, 1000, 50, t);     // A proper lap counts.
  EXPECT_EQ(p.lapsCompleted(), 1);
}

TEST(TrackProgress, ReversingOverTheLineCountsNoLap) {
  const Centerline line = hairpinLoop();
  TrackProgress p(line, ProgressSettings{}, line[0].position, 0.0);
  double t = 0;
  drive(p, line, 0, 1010, 50, t);   // One lap, 10 points past the line.
  ASSERT_EQ(p.lapsCompleted(), 1);
  drive(p, line, 10, -20, 5, t);    // Back over the line...
  drive(p, line, -10, 20, 5, t);    // ...and forwards over it again.
  EXPECT_EQ(p.lapsCompleted(), 1);
}

TEST(TrackProgress, AFlyingStartTimesFromTheLine) {
  const Centerline line = hairpinLoop();
  ProgressSettings s;
  s.flying_start = true;
  TrackProgress p(line, s, line[-50].position, 0.0);
  double t = 0;
  drive(p, line, -50, 1050.5, 50, t);
  ASSERT_EQ(p.lapsCompleted(), 1);
  EXPECT_NEAR(p.laps()[0].time_s, line.length() / 50, 0.05);
}

}  // namespace redline

namespace redline {

TEST(TrackProgress, AVoidedLapIsNotCountedAndTheNextOneIs) {
  const Centerline line = hairpinLoop();
  TrackProgress p(line, ProgressSettings{}, line[0].position, 0.0);
  double t = 0;
  drive(p, line, 0, 500, 50, t);
  p.voidLap();  // Left the road half way round.
  EXPECT_TRUE(p.lapVoid());
  drive(p, line, 500, 500.5, 50, t);
  EXPECT_EQ(p.lapsCompleted(), 0) << "the lap it left the road on";
  EXPECT_FALSE(p.lapVoid());
  drive(p, line, 1000.5, 1000, 50, t);
  ASSERT_EQ(p.lapsCompleted(), 1);
  EXPECT_NEAR(p.laps()[0].time_s, line.length() / 50, 0.05) << "timed from the line, not from the void lap's start";
}

TEST(TrackLimits, OutsideTheWallsIsBeyondTheEdgeOrAboveTheWall) {
  const Centerline line = hairpinLoop();  // 6 m half width.
  const CenterlinePoint& p = line[100];
  const auto at = [&](double left_m, double up_m) {
    return Vec3{p.position.x + p.left.x * left_m, p.position.y + p.left.y * left_m, p.position.z + up_m};
  };
  EXPECT_FALSE(TrackLimits::outside(line, 100, at(0, 0.5), 5.0));
  EXPECT_FALSE(TrackLimits::outside(line, 100, at(-6.5, 0.5), 5.0)) << "leaning on the wall";
  EXPECT_TRUE(TrackLimits::outside(line, 100, at(9, 0.5), 5.0)) << "over the left wall";
  EXPECT_TRUE(TrackLimits::outside(line, 100, at(-9, 0.5), 5.0)) << "over the right wall";
  EXPECT_TRUE(TrackLimits::outside(line, 100, at(0, 9.5), 5.0)) << "thrown above the walls";
  EXPECT_FALSE(TrackLimits::outside(line, 100, at(0, 4.0), 5.0)) << "a jump below the walls' top";
}

}  // namespace redline
