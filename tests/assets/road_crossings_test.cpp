#include "assets/road_crossings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

// A figure of eight (x = 420 sin t, y = 170 sin 2t, m, from t = 90°) whose second pass through
// the middle stands `bridge_m` over the first, level 30 m either side and eased by a cosine over
// 220 m: the shipped figure_eight.toml's shape, with the bridge's height to choose.
std::string figureEight(double bridge_m) {
  constexpr double kPi = 3.14159265358979323846;
  const int n = 120;
  std::string points;
  const double lap_t = 2 * kPi;
  for (int k = 0; k < n; ++k) {
    const double t = kPi / 2 + lap_t * k / n;
    // The second crossing is at t = 2π: a quarter-lap's parameter from 3π/2 either side. The
    // road runs |(420 cos t, 340 cos 2t)| = 540 m per radian of t there; close enough for a test.
    const double from_crossing_m = std::fabs(t - 2 * kPi) * 540;
    double z = 0;
    if (from_crossing_m <= 30) {
      z = bridge_m;
    } else if (from_crossing_m < 250) {
      z = bridge_m * 0.5 * (1 + std::cos(kPi * (from_crossing_m - 30) / 220));
    }
    char p[96];
    std::snprintf(p, sizeof p, "[%.1f, %.1f, %.2f], ", 420 * std::sin(t), 170 * std::sin(2 * t), z);
    points += p;
  }
  return "[track]\nname = \"eight\"\nroad_width_m = 12\nwall_height_m = 5\nsectors = 3\npoints = [" + points + "]\n";
}

TEST(RoadCrossings, AFigureEightWithABridgeBuildsAndOneWithoutClearanceIsRefusedNamingThePlace) {
  const Result<TrackSpec> high = parseTrackSpec(figureEight(7), "eight.toml");
  ASSERT_TRUE(high.ok()) << high.error().message();
  const Result<Track> built = buildTrack(high.value());
  ASSERT_TRUE(built.ok()) << built.error().message();

  const Result<TrackSpec> low = parseTrackSpec(figureEight(4), "low_eight.toml");
  ASSERT_TRUE(low.ok()) << low.error().message();
  const Result<Track> refused = buildTrack(low.value());
  ASSERT_FALSE(refused.ok());
  const std::string message = refused.error().message();
  EXPECT_NE(message.find("low_eight.toml"), std::string::npos) << message;
  EXPECT_NE(message.find("bridge at least 6 m"), std::string::npos) << message;
  EXPECT_NE(message.find("a crossing near ("), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;

  const Result<TrackSpec> flat = parseTrackSpec(figureEight(0), "flat_eight.toml");
  ASSERT_TRUE(flat.ok());
  const Result<Track> overlap = buildTrack(flat.value());
  ASSERT_FALSE(overlap.ok());
  EXPECT_NE(overlap.error().message().find("an overlap near ("), std::string::npos) << overlap.error().message();
}

// Under the bridge, over the lower road's width (its walls' half metre in from each edge) and
// along it as far as the deck is wide, nothing of the track stands between the road and the
// deck's underside: neither the upper road's collision (its walls) nor anything drawn.
TEST(RoadCrossings, TheLowerRoadIsClearUnderTheBridge) {
  const Track track = buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/figure_eight.toml").value()).value();
  const Centerline& line = track.centerline;
  const RoadCrossings c = findCrossings(line, 12);
  ASSERT_TRUE(c.any());
  // The lower pass's point nearest the middle of the eight.
  int lower = -1;
  for (int i = 0; i < line.size(); ++i) {
    if (!c.under[static_cast<std::size_t>(i)]) continue;
    if (lower < 0 || std::hypot(line[i].position.x, line[i].position.y) <
                         std::hypot(line[lower].position.x, line[lower].position.y)) {
      lower = i;
    }
  }
  ASSERT_GE(lower, 0);
  const CenterlinePoint& p = line[lower];
  EXPECT_LT(std::hypot(p.position.x, p.position.y), 3.0);
  auto inBox = [&](const Vec3& v) {
    const double dx = v.x - p.position.x, dy = v.y - p.position.y;
    const double across = dx * p.left.x + dy * p.left.y;
    const double along = dx * p.tangent.x + dy * p.tangent.y;
    const double above = v.z - p.position.z;
    return std::fabs(across) < p.half_width_m - 0.5 && std::fabs(along) < 20 && above > 0.05 &&
           above < kBridgeClearanceM - kBridgeDeckM;
  };
  int checked = 0;
  for (const TriangleMesh* mesh : {&track.collision, &track.visual}) {
    for (const auto& t : mesh->triangles) {
      const Vec3 &a = mesh->vertices[t[0]], &b = mesh->vertices[t[1]], &d = mesh->vertices[t[2]];
      const Vec3 centroid{(a.x + b.x + d.x) / 3, (a.y + b.y + d.y) / 3, (a.z + b.z + d.z) / 3};
      EXPECT_FALSE(inBox(a) || inBox(b) || inBox(d) || inBox(centroid))
          << "a triangle under the bridge at (" << centroid.x << ", " << centroid.y << ", " << centroid.z << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  // And the deck is there to see from below: triangles facing down over the lower road.
  int underside = 0;
  for (const auto& t : track.visual.triangles) {
    const Vec3 &a = track.visual.vertices[t[0]], &b = track.visual.vertices[t[1]], &d = track.visual.vertices[t[2]];
    const double nz = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
    const double z = (a.z + b.z + d.z) / 3 - p.position.z;
    if (nz < 0 && std::hypot((a.x + b.x + d.x) / 3 - p.position.x, (a.y + b.y + d.y) / 3 - p.position.y) < 10 &&
        z > kBridgeClearanceM - kBridgeDeckM - 0.5) {
      ++underside;
    }
  }
  EXPECT_GT(underside, 0);
}

}  // namespace
}  // namespace redline
