#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "assets/scenery/scenery_layout.h"
#include "assets/scenery/scenery_meshes.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

Track shipped(const std::string& name) {
  return buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/" + name + ".toml").value()).value();
}

// A stadium: two 500 m straights joined by half circles of 60 m, run anticlockwise from the
// middle of the bottom straight, 12 m wide. Its two braking zones, its outsides and its main
// straight are known exactly.
constexpr double kStraightM = 500, kRadiusM = 60;
Track stadium() {
  const double perimeter = 2 * kStraightM + 2 * std::numbers::pi * kRadiusM;
  std::vector<Vec3> points;
  for (int i = 0; i < kCenterlinePoints; ++i) {
    double s = perimeter * i / kCenterlinePoints + 0.5 * kStraightM;  // From the bottom straight's middle.
    s = std::fmod(s, perimeter);
    const double arc = std::numbers::pi * kRadiusM;
    Vec3 p;
    if (s < kStraightM) {
      p = {s, 0, 0};
    } else if (s < kStraightM + arc) {
      const double a = (s - kStraightM) / kRadiusM;
      p = {kStraightM + kRadiusM * std::sin(a), kRadiusM - kRadiusM * std::cos(a), 0};
    } else if (s < 2 * kStraightM + arc) {
      p = {kStraightM - (s - kStraightM - arc), 2 * kRadiusM, 0};
    } else {
      const double a = (s - 2 * kStraightM - arc) / kRadiusM;
      p = {-kRadiusM * std::sin(a), kRadiusM + kRadiusM * std::cos(a), 0};
    }
    points.push_back({p.x - 0.5 * kStraightM, p.y, p.z});
  }
  Track t;
  t.name = "stadium";
  t.centerline = Centerline(points, 6.0);
  return t;
}

// The road surface's height under p, at its nearest centreline point in plan (nearest in 3-D,
// a point high over the road can find one up the hill). No shipped track here has a bridge.
double roadZ(const Centerline& line, const Vec3& p) {
  int best = 0;
  for (int i = 1; i < line.size(); ++i) {
    if (std::hypot(line[i].position.x - p.x, line[i].position.y - p.y) <
        std::hypot(line[best].position.x - p.x, line[best].position.y - p.y)) {
      best = i;
    }
  }
  return line[best].surfaceZ(line.lateralOffset(best, p));
}

void expectNothingOnTheRoad(const Track& track) {
  const SceneryLayout layout = layScenery(track);
  const SceneryMeshes m = buildSceneryMeshes(track, layout);
  ASSERT_FALSE(m.opaque.vertices.empty());
  int checked = 0;
  for (std::size_t v = 0; v < m.opaque.vertices.size(); v += 7) {
    const Vec3& p = m.opaque.vertices[v];
    const double beyond = distanceBeyondRoadEdge(track.centerline, p);
    // A tyre stack bulges 22 cm in front of the wall; past that, only paint on the road (within 2 cm
    // of its surface) and the gantry's beam (high over it).
    if (beyond >= -0.25) continue;
    const double above = p.z - roadZ(track.centerline, p);
    EXPECT_TRUE(above <= 0.02 || above >= 5.0) << track.name << ": a vertex " << -beyond << " m onto the road, "
                                                << above << " m above it, at (" << p.x << ", " << p.y << ")";
    ++checked;
  }
  EXPECT_GT(checked, 0) << "the start line and the gantry's beam are over the road";
  for (const Vec3& p : m.fence.vertices) EXPECT_GT(distanceBeyondRoadEdge(track.centerline, p), -0.25);
}

TEST(SceneryLayout, NothingStandsOnTheRoad) {
  expectNothingOnTheRoad(stadium());
  expectNothingOnTheRoad(shipped("proving_ground"));
  expectNothingOnTheRoad(shipped("hill_circuit"));
}

TEST(SceneryLayout, TreesAndBushesStandClearOfTheRoad) {
  const ScenerySettings s;
  for (const Track& track : {stadium(), shipped("hill_circuit")}) {
    const SceneryLayout layout = layScenery(track, s);
    EXPECT_GT(layout.trees.size(), 100u) << track.name;
    EXPECT_GT(layout.bushes.size(), 10u) << track.name;
    for (const PropPlacement& t : layout.trees) {
      EXPECT_GE(distanceBeyondRoadEdge(track.centerline, t.base), s.tree_clearance_m);
    }
    for (const PropPlacement& b : layout.bushes) {
      EXPECT_GE(distanceBeyondRoadEdge(track.centerline, b.base), s.bush_clearance_m);
    }
    // Stood on the ground, not in the air or under it.
    for (const PropPlacement& t : layout.trees) {
      EXPECT_NEAR(t.base.z, groundHeight(track, t.base.x, t.base.y), 1e-9);
    }
  }
}

TEST(SceneryLayout, ACityHasLampsAndConcreteAndNoTrees) {
  const Track city = shipped("greeble_city");
  const SceneryLayout layout = layScenery(city);
  EXPECT_TRUE(layout.city);
  EXPECT_TRUE(layout.trees.empty());
  EXPECT_GT(layout.lamps.size(), 20u);
  EXPECT_FALSE(layout.crossings.empty());
  for (const BarrierRun& r : layout.barriers) EXPECT_EQ(r.kind, BarrierKind::Concrete);
}

TEST(SceneryLayout, BoardsCountDownToEachBrakingZoneOfTheStadium) {
  const Track track = stadium();
  const Centerline& line = track.centerline;
  const SceneryLayout layout = layScenery(track);
  // The two bends begin where the straights end: 250 m and 250 + 500 + π·60 m from the start.
  ASSERT_EQ(layout.braking_points.size(), 2u);
  const double bends[2] = {0.5 * kStraightM, 1.5 * kStraightM + std::numbers::pi * kRadiusM};
  for (int k = 0; k < 2; ++k) {
    // The averaged curvature crosses 1/200 m before the bend proper: within the window's reach.
    EXPECT_NEAR(line[layout.braking_points[static_cast<std::size_t>(k)]].distance_m, bends[k], 30.0);
  }
  ASSERT_EQ(layout.boards.size(), 6u);
  for (std::size_t b = 0; b < layout.boards.size(); ++b) {
    const DistanceBoard& d = layout.boards[b];
    const int zone = layout.braking_points[b / 3];
    const double before = std::fmod(line[zone].distance_m - line[d.point].distance_m + line.length(), line.length());
    EXPECT_NEAR(before, d.metres, 1.5) << "board " << d.metres;
    // Beyond the wall, facing the cars that come up to it.
    EXPECT_GT(distanceBeyondRoadEdge(line, d.base), 0.5);
    EXPECT_LT(d.facing.x * line[d.point].tangent.x + d.facing.y * line[d.point].tangent.y, -0.99);
  }
}

TEST(SceneryLayout, TyresOnTheOutsideOfTheBendsOnly) {
  const Track track = stadium();
  const Centerline& line = track.centerline;
  // Anticlockwise: both bends turn left, their outside is the right (−1).
  const std::vector<BarrierKind> right = barrierKinds(line, -1, false);
  const std::vector<BarrierKind> left = barrierKinds(line, 1, false);
  int tyres_right = 0;
  for (int i = 0; i < line.size(); ++i) {
    EXPECT_NE(left[static_cast<std::size_t>(i)], BarrierKind::TyreWall) << "the inside of a bend at point " << i;
    const bool mid_bend = std::fabs(line[i].curvature - 1 / kRadiusM) < 1e-3;
    if (mid_bend) {
      EXPECT_EQ(right[static_cast<std::size_t>(i)], BarrierKind::TyreWall) << "point " << i;
    }
    tyres_right += right[static_cast<std::size_t>(i)] == BarrierKind::TyreWall ? 1 : 0;
  }
  EXPECT_GT(tyres_right, 100);
  // The main straight, either side of the start line, is concrete on the left.
  EXPECT_EQ(left[0], BarrierKind::Concrete);
  EXPECT_EQ(left[static_cast<std::size_t>(line.size() - 50)], BarrierKind::Concrete);
}

TEST(SceneryLayout, TheGantrySpansTheStartLine) {
  for (const Track& track : {stadium(), shipped("proving_ground")}) {
    const SceneryLayout layout = layScenery(track);
    const CenterlinePoint& p = track.centerline[0];
    const Gantry& g = layout.gantry;
    const double mx = 0.5 * (g.left_foot.x + g.right_foot.x), my = 0.5 * (g.left_foot.y + g.right_foot.y);
    EXPECT_LT(std::hypot(mx - p.position.x, my - p.position.y), 0.5) << track.name;
    EXPECT_GT(std::hypot(g.left_foot.x - g.right_foot.x, g.left_foot.y - g.right_foot.y), 2 * p.half_width_m + 2);
    EXPECT_GT(distanceBeyondRoadEdge(track.centerline, g.left_foot), 1.0);
    EXPECT_GT(distanceBeyondRoadEdge(track.centerline, g.right_foot), 1.0);
    EXPECT_NEAR(g.facing.x, -p.tangent.x, 1e-9);
    EXPECT_NEAR(g.facing.y, -p.tangent.y, 1e-9);
    // Five pods, two lamps each, on and off alike.
    const SceneryMeshes m = buildSceneryMeshes(track, layout);
    EXPECT_EQ(m.lights_on.triangleCount(), static_cast<std::size_t>(kStartLights * m.pod_triangles));
    EXPECT_EQ(m.lights_off.triangleCount(), m.lights_on.triangleCount());
  }
}

TEST(SceneryLayout, GrandstandsFaceTheMainStraightFromOutsideTheLap) {
  const Track track = stadium();
  const SceneryLayout layout = layScenery(track);
  ASSERT_EQ(layout.stands.size(), 2u);
  for (const Grandstand& g : layout.stands) {
    // Anticlockwise: the infield is on the left (y > 0), the stands below the bottom straight.
    EXPECT_LT(g.front.y, -6.0);
    EXPECT_GT(std::sin(g.yaw_rad), 0.99);  // Facing +y, the road.
  }
}

TEST(SceneryLayout, WithRunOffTheDressingStandsAtTheMovedWalls) {
  // tests/data/tracks/greeble_runoff.toml: Greeble City's road with 6 m of gravel each side.
  const Track track = buildTrack(loadTrackSpec(std::string(REDLINE_TEST_DATA_DIR) + "/tracks/greeble_runoff.toml").value()).value();
  ASSERT_GT(track.runoff_m, 0);
  const Centerline walls = wallLine(track);
  ASSERT_EQ(walls.size(), track.centerline.size());
  for (int i = 0; i < walls.size(); i += 37) {
    EXPECT_NEAR(walls[i].half_width_m, track.centerline[i].half_width_m + track.runoff_m, 1e-9);
    EXPECT_NEAR(walls[i].position.x, track.centerline[i].position.x, 1e-9);
  }
  // The gantry's feet beyond the moved walls, not on the run-off.
  const SceneryLayout layout = layScenery(track);
  EXPECT_GT(distanceBeyondRoadEdge(track.centerline, layout.gantry.left_foot), track.runoff_m + 1.0);
  EXPECT_GT(distanceBeyondRoadEdge(track.centerline, layout.gantry.right_foot), track.runoff_m + 1.0);
}

TEST(SceneryMeshes, LowsPropsHaveFewerTrianglesAndTheSameSize) {
  const TriangleMesh tree = coniferMesh(), low = coniferMeshLow();
  EXPECT_LT(2 * low.triangleCount(), tree.triangleCount());
  auto top = [](const TriangleMesh& m) {
    double z = 0;
    for (const Vec3& v : m.vertices) z = std::max(z, v.z);
    return z;
  };
  EXPECT_NEAR(top(low), top(tree), 0.01);  // The same tree from afar, not a smaller one.
  EXPECT_LT(bushMeshLow().triangleCount(), bushMesh().triangleCount());
}

TEST(SceneryMeshes, SevenSegmentDigits) {
  int lit[10] = {};
  for (int d = 0; d < 10; ++d) {
    for (bool on : sevenSegments(d)) lit[d] += on ? 1 : 0;
  }
  EXPECT_EQ(lit[8], 7);
  EXPECT_EQ(lit[1], 2);
  EXPECT_EQ(lit[0], 6);
  EXPECT_EQ(lit[3], 5);
  EXPECT_FALSE(sevenSegments(0)[6]);  // 0 has no middle bar.
}

}  // namespace
}  // namespace redline
