// Track progress on a road that passes over itself: the search for the car's centerline point
// must stay on the car's level at the crossing (issue 18, item 3).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/race/track_limits.h"
#include "sim/track/centerline.h"
#include "sim/track/track_progress.h"

namespace redline {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A figure of eight (x = 420 sin t, y = `b_m` sin 2t, m; half width `half_m`) from t = 90°: the first pass through the
// middle (t = 180°, point 250) on the ground, the second (t = 360°, point 750) 7 m up, eased by
// a cosine over a quarter of the lap either side.
Centerline eight(double b_m = 170, double half_m = 6) {
  std::vector<Vec3> p;
  for (int k = 0; k < 1000; ++k) {
    const double t = kPi / 2 + 2 * kPi * k / 1000;
    const double from_bridge = std::fabs(k - 750) / 250.0;  // 0 at the bridge, 1 at the ends.
    const double z = from_bridge < 0.1 ? 7.0 : 7.0 * 0.5 * (1 + std::cos(kPi * std::min(1.0, (from_bridge - 0.1) / 0.8)));
    p.push_back({420 * std::sin(t), b_m * std::sin(2 * t), z});
  }
  return Centerline(p, half_m);
}

TEST(CrossingProgress, TheWholeLapSearchKeepsEachLevel) {
  const Centerline line = eight();
  EXPECT_NEAR(line[250].position.x, 0, 1e-6);
  EXPECT_NEAR(line[750].position.x, 0, 1e-6);
  // At the middle, on the ground, anywhere across the road's width: the lower pass.
  for (double across = -5.5; across <= 5.5; across += 0.5) {
    const CenterlinePoint& low = line[250];
    const Vec3 car{low.left.x * across, low.left.y * across, 0.5};
    EXPECT_LT(std::abs(line.delta(250, line.nearest(car))), 5) << across;
    const CenterlinePoint& high = line[750];
    const Vec3 on_bridge{high.left.x * across, high.left.y * across, 7.5};
    EXPECT_LT(std::abs(line.delta(750, line.nearest(on_bridge))), 5) << across;
  }
}

// A shallow crossing (32°) of a wide road (18 m): 14 m along the lower road from the crossing,
// the bridge's centre is over the lower road's edge, 6.5 m above a car there and 8.5 m across
// from the car's own road's centre, so the nearest point in 3-D is the bridge's. The car is still
// on the lower road, and the search says so, and the other way round on the bridge.
TEST(CrossingProgress, AShallowCrossingOfAWideRoadKeepsTheCarOnItsLevel) {
  const Centerline line = eight(60, 9);
  for (const int middle : {250, 750}) {
    for (int k = middle - 12; k <= middle + 12; ++k) {
      for (const double across : {-8.5, 8.5}) {
        const CenterlinePoint& p = line[k];
        const Vec3 car{p.position.x + p.left.x * across, p.position.y + p.left.y * across, p.position.z + 0.5};
        const int at = line.nearest(car);
        EXPECT_LE(std::abs(line.delta(k, at)), 2) << "point " << k << ", " << across << " m left: point " << at;
        EXPECT_FALSE(TrackLimits::outside(line, at, car, 5.0)) << k << ", " << across;
      }
    }
  }
}

// A car driven round the lap at the centre, 0.5 m over the road: its point is always the one
// it is passing (never the other pass's at the crossing), three laps count, it never goes the
// wrong way and it is never outside the walls, over the bridge or under it.
TEST(CrossingProgress, LapsCountThroughTheCrossingOnBothLevels) {
  const Centerline line = eight();
  ProgressSettings settings;
  TrackProgress progress(line, settings, line[0].position, 0);
  constexpr double kDt = 1.0 / 240;
  constexpr double kSpeed = 50;  // m/s
  double s = 0, t = 0;
  int worst_offset = 0;
  while (progress.lapsCompleted() < 3 && t < 600) {
    s += kSpeed * kDt;
    t += kDt;
    const double along = std::fmod(s, line.length());
    int i = 0;
    while (i + 1 < line.size() && line[i + 1].distance_m <= along) ++i;
    const CenterlinePoint& a = line[i];
    const CenterlinePoint& b = line[i + 1];
    const double f = (along - a.distance_m) / std::max(1e-9, (i + 1 < line.size() ? b.distance_m : line.length()) - a.distance_m);
    // A little to the left of the centre, where the other pass's centre is closer in plan.
    const Vec3 car{a.position.x + (b.position.x - a.position.x) * f + a.left.x * 4,
                   a.position.y + (b.position.y - a.position.y) * f + a.left.y * 4,
                   a.position.z + (b.position.z - a.position.z) * f + 0.5};
    const Vec3 velocity{a.tangent.x * kSpeed, a.tangent.y * kSpeed, 0};
    progress.update(car, velocity, t, kDt);
    worst_offset = std::max(worst_offset, std::abs(line.delta(i, progress.index())));
    ASSERT_FALSE(TrackLimits::outside(line, progress.index(), car, 5.0)) << "at point " << i;
  }
  EXPECT_EQ(progress.lapsCompleted(), 3);
  EXPECT_LE(worst_offset, 2);
  EXPECT_EQ(progress.wrongWayEvents(), 0);
}

}  // namespace
}  // namespace redline
