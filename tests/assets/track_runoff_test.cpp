// Run-off (track spec keys runoff_m, runoff_surface): parsed, refused when wrong, and built as a
// tagged strip between the road's edge and the wall, the wall moved out by its width.

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/world/nearby_triangles.h"
#include "sim/world/physics_world.h"

namespace redline {
namespace {

const char* kSquare = R"([track]
name = "Square"
road_width_m = 12
wall_height_m = 5
sectors = 3
points = [[0, 0], [500, 0], [500, 500], [0, 500]]
)";

std::string withKeys(const std::string& keys) {
  std::string s = kSquare;
  s.insert(s.find("sectors"), keys);
  return s;
}

Error parseError(const std::string& text) {
  const Result<TrackSpec> spec = parseTrackSpec(text, "bad.toml");
  EXPECT_FALSE(spec.ok()) << "expected the spec to be rejected";
  return spec.ok() ? Error{} : spec.error();
}

// The ray from `from` to `to` on the track's collision mesh.
RayHit ray(const Track& track, const Vec3& from, const Vec3& to) {
  PhysicsWorld world;
  world.addStaticMesh(track.collision, 0.9);
  const btVector3 a(static_cast<btScalar>(from.x), static_cast<btScalar>(from.y), static_cast<btScalar>(from.z));
  const btVector3 b(static_cast<btScalar>(to.x), static_cast<btScalar>(to.y), static_cast<btScalar>(to.z));
  btVector3 low = a, high = a;
  low.setMin(b);
  high.setMax(b);
  NearbyTriangles near;
  world.gatherNearby(low, high, nullptr, near);
  return world.rayTest(a, b, nullptr, near);
}

// A point `left_m` left of the centre at lap point `i`, `up_m` above the road.
Vec3 across(const Track& track, int i, double left_m, double up_m) {
  const CenterlinePoint& p = track.centerline[i];
  return {p.position.x + p.left.x * left_m, p.position.y + p.left.y * left_m, p.surfaceZ(left_m) + up_m};
}

}  // namespace

TEST(TrackRunoff, TheKeysRoundTrip) {
  const Result<TrackSpec> spec = parseTrackSpec(withKeys("runoff_m = 6.5\nrunoff_surface = \"gravel\"\n"), "r.toml");
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  EXPECT_EQ(spec.value().runoff_m, 6.5);
  EXPECT_EQ(spec.value().runoff_surface, Surface::Gravel);
  const Result<TrackSpec> grass = parseTrackSpec(withKeys("runoff_m = 3\n"), "r.toml");
  ASSERT_TRUE(grass.ok()) << grass.error().message();
  EXPECT_EQ(grass.value().runoff_surface, Surface::Grass);  // The default surface.
  const Result<TrackSpec> none = parseTrackSpec(kSquare, "r.toml");
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none.value().runoff_m, 0.0);  // Off by default.
}

TEST(TrackRunoff, BadValuesAreRefusedNamingTheKey) {
  Error e = parseError(withKeys("runoff_m = -1\n"));
  EXPECT_EQ(e.file, "bad.toml");
  EXPECT_EQ(e.key, "track.runoff_m");
  e = parseError(withKeys("runoff_m = 80\n"));
  EXPECT_EQ(e.key, "track.runoff_m");
  e = parseError(withKeys("runoff_m = 5\nrunoff_surface = \"sand\"\n"));
  EXPECT_EQ(e.key, "track.runoff_surface");
  EXPECT_NE(e.message().find("gravel"), std::string::npos) << e.message();
  e = parseError(withKeys("runoff_surface = \"grass\"\n"));
  EXPECT_EQ(e.key, "track.runoff_surface");
  EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();  // One line.
}

TEST(TrackRunoff, ARunoffWiderThanABendAllowsIsRefused) {
  // A 100 m square's corners are splined into bends of a few tens of metres' radius: the road
  // alone builds, but 45 m of run-off beyond its 6 m half width folds their inner edge.
  std::string small = kSquare;
  small.replace(small.find("[[0, 0], [500, 0], [500, 500], [0, 500]]"), 40, "[[0, 0], [100, 0], [100, 100], [0, 100]]");
  const Result<TrackSpec> road = parseTrackSpec(small, "bad.toml");
  ASSERT_TRUE(road.ok()) << road.error().message();
  ASSERT_TRUE(buildTrack(road.value()).ok());
  small.insert(small.find("sectors"), "runoff_m = 45\n");
  const Result<TrackSpec> spec = parseTrackSpec(small, "bad.toml");
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  const Result<Track> track = buildTrack(spec.value());
  ASSERT_FALSE(track.ok());
  EXPECT_EQ(track.error().key, "track.runoff_m");
  EXPECT_EQ(track.error().message().find('\n'), std::string::npos) << track.error().message();
}

TEST(TrackRunoff, WithoutRunoffTheMeshIsUntaggedAndTheWallAtTheEdge) {
  const Result<TrackSpec> spec = parseTrackSpec(kSquare, "r.toml");
  ASSERT_TRUE(spec.ok());
  const Result<Track> track = buildTrack(spec.value());
  ASSERT_TRUE(track.ok()) << track.error().message();
  EXPECT_TRUE(track.value().collision.surfaces.empty());
  const Track& t = track.value();
  const double half = t.centerline[10].half_width_m;
  const RayHit wall = ray(t, across(t, 10, 0, 1), across(t, 10, half + 20, 1));
  ASSERT_TRUE(wall.hit);
  EXPECT_NEAR(wall.fraction * (half + 20), half, 0.01);
}

TEST(TrackRunoff, TheWallStandsTheRunoffsWidthOutAndTheStripIsItsSurface) {
  const double runoff = 6;
  const Result<TrackSpec> spec = parseTrackSpec(withKeys("runoff_m = 6\nrunoff_surface = \"gravel\"\n"), "r.toml");
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  const Result<Track> built = buildTrack(spec.value());
  ASSERT_TRUE(built.ok()) << built.error().message();
  const Track& t = built.value();
  EXPECT_EQ(t.runoff_m, runoff);
  ASSERT_EQ(t.collision.surfaces.size(), t.collision.triangles.size());
  for (const int i : {10, 300, 700}) {
    const double half = t.centerline[i].half_width_m;
    for (const double side : {1.0, -1.0}) {
      const double reach = half + runoff + 20;
      const RayHit wall = ray(t, across(t, i, 0, 1), across(t, i, side * reach, 1));
      ASSERT_TRUE(wall.hit);
      EXPECT_NEAR(wall.fraction * reach, half + runoff, 0.01) << "point " << i << " side " << side;
      const RayHit on_runoff = ray(t, across(t, i, side * (half + 0.5 * runoff), 1), across(t, i, side * (half + 0.5 * runoff), -1));
      ASSERT_TRUE(on_runoff.hit);
      EXPECT_EQ(on_runoff.surface, Surface::Gravel);
      const RayHit on_road = ray(t, across(t, i, side * (half - 0.5), 1), across(t, i, side * (half - 0.5), -1));
      ASSERT_TRUE(on_road.hit);
      EXPECT_EQ(on_road.surface, Surface::Asphalt);
    }
  }
}

}  // namespace redline
