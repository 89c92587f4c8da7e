#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "assets/scenery/scenery_layout.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

struct Facing {
  int up = 0, down = 0, towards_road = 0, away_from_road = 0;
};

Facing facing(const std::string& name) {
  const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/" + name + ".toml").value()).value();
  Facing f;
  const TriangleMesh& m = track.visual;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (len == 0) continue;
    if (std::fabs(nz) > 0.2 * len) {
      (nz > 0 ? f.up : f.down)++;
      continue;
    }
    const Vec3 centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    const CenterlinePoint& p = track.centerline[track.centerline.nearest(centroid)];
    const double dx = p.position.x - centroid.x, dy = p.position.y - centroid.y;
    if (std::hypot(dx, dy) > p.half_width_m + 0.5) continue;  // Not a track wall (the city).
    (nx * dx + ny * dy > 0 ? f.towards_road : f.away_from_road)++;
  }
  return f;
}

// The renderer culls back faces of a procedural track (Track::visual_one_sided): a surface
// wound the wrong way would vanish. Every one must face up, and every wall the road.
TEST(VisualWinding, EveryShippedTrackFacesUpAndItsWallsFaceTheRoad) {
  for (const char* name : {"greeble_city", "hill_circuit", "proving_ground"}) {
    const Facing f = facing(name);
    EXPECT_GT(f.up, 1000) << name;
    EXPECT_EQ(f.down, 0) << name;
    // Two walls, 1000 sections, two triangles each, but for the sections the dressing gives a
    // guardrail (its earth bank stands there instead: track_builder.cpp's visualWalls). A city's
    // are all concrete: 4000.
    const Track track =
        buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/" + name + ".toml").value()).value();
    int sections = 0;
    for (int side : {1, -1}) {
      for (BarrierKind k : barrierKinds(wallLine(track), side, !track.occluders.empty())) {
        sections += k == BarrierKind::Guardrail ? 0 : 1;
      }
    }
    EXPECT_EQ(f.towards_road, 2 * sections) << name;
    EXPECT_EQ(f.away_from_road, 0) << name;
  }
  EXPECT_EQ(facing("greeble_city").towards_road, 4000);
}

TEST(VisualWinding, CastersComeFirstAndAreTheWallsAndBuildings) {
  const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml").value()).value();
  ASSERT_LT(track.visual_casters, track.visual.triangleCount());
  // Past the casters only flat ground-level surfaces: nothing higher than a kerb above the road.
  double highest = -1e9;
  for (std::size_t t = track.visual_casters; t < track.visual.triangleCount(); ++t) {
    for (std::uint32_t v : track.visual.triangles[t]) highest = std::max(highest, track.visual.vertices[v].z);
  }
  EXPECT_LT(highest, 0.1);
  EXPECT_TRUE(track.visual_one_sided);
}

}  // namespace
}  // namespace redline
