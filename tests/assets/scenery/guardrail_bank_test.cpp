#include <gtest/gtest.h>

#include <cmath>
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

struct WallFace {
  int point = 0;    ///< The centreline point nearest the triangle.
  int side = 0;     ///< +1 left, −1 right.
  double top_m = 0; ///< Its highest corner over the road's edge there.
  double beyond_m = 0;  ///< Its centroid beyond the road's nearer edge (distanceBeyondRoadEdge).
};

// The upright triangles of `mesh` facing across the road at the wall line (within `within_m` of
// it, beyond or in front), each with its point, its side and how high it reaches above the
// road's edge.
std::vector<WallFace> uprightAtTheWall(const Track& track, const TriangleMesh& mesh, double within_m) {
  const Centerline walls = wallLine(track);
  std::vector<WallFace> out;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (len == 0 || std::fabs(nz) > 0.2 * len) continue;  // Not upright.
    const Vec3 centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    const int i = walls.nearest(centroid);
    // Facing across the road, as a wall does (not a cap or a post's side, which face along it).
    if (std::fabs(nx * walls[i].tangent.x + ny * walls[i].tangent.y) > 0.5 * len) continue;
    const double across = walls.lateralOffset(i, centroid);
    const int side = across >= 0 ? 1 : -1;
    if (std::fabs(std::fabs(across) - walls[i].half_width_m) > within_m) continue;
    // Each corner against the road's edge at its own nearest point: on a grade the edge climbs
    // along a section.
    const auto above = [&](const Vec3& v) {
      const int j = walls.nearest(v);
      return v.z - walls[j].surfaceZ(side * walls[j].half_width_m);
    };
    out.push_back({i, side, std::max({above(a), above(b), above(c)}), distanceBeyondRoadEdge(track.centerline, centroid)});
  }
  return out;
}

// Whether point i and its neighbours on `side` all have a guardrail: a triangle near a run's end
// may find its nearest point across the boundary.
bool guardrailAround(const std::vector<BarrierKind>& kinds, const Centerline& line, int i) {
  for (int d = -1; d <= 1; ++d) {
    if (kinds[static_cast<std::size_t>(line.wrap(i + d))] != BarrierKind::Guardrail) return false;
  }
  return true;
}

TEST(GuardrailBank, NoPlainWallStandsBehindAGuardrail) {
  for (const std::string name : {"hill_circuit", "proving_ground"}) {
    const Track track = shipped(name);
    const Centerline walls = wallLine(track);
    const std::vector<BarrierKind> left = barrierKinds(walls, 1, false), right = barrierKinds(walls, -1, false);
    int behind_guardrail = 0, elsewhere = 0;
    for (const WallFace& f : uprightAtTheWall(track, track.visual, 0.05)) {
      if (f.top_m < 1.0) continue;  // The plain wall is 1.1 m tall; the kerbs are flat.
      if (guardrailAround(f.side > 0 ? left : right, walls, f.point)) {
        ++behind_guardrail;
      } else {
        ++elsewhere;
      }
    }
    EXPECT_EQ(behind_guardrail, 0) << name;
    EXPECT_GT(elsewhere, 100) << name << ": the plain wall still stands behind the concrete and the tyres";
  }
}

TEST(GuardrailBank, ItsFaceSlopesBackFromTheRoadsEdge) {
  // Behind a guardrail nothing upright stands higher than the rail's top (0.78 m; its posts
  // reach it): the bank's face slopes back, it is not a wall of earth. The concrete is 1.12 m.
  const Track track = shipped("hill_circuit");
  const Centerline walls = wallLine(track);
  const std::vector<BarrierKind> left = barrierKinds(walls, 1, false), right = barrierKinds(walls, -1, false);
  const SceneryMeshes m = buildSceneryMeshes(track, layScenery(track));
  int rails = 0;
  for (const WallFace& f : uprightAtTheWall(track, m.opaque, 0.25)) {
    if (!guardrailAround(f.side > 0 ? left : right, walls, f.point)) continue;
    EXPECT_LE(f.top_m, 0.85) << "an upright face " << f.top_m << " m tall behind the guardrail at point " << f.point
                             << ", " << f.beyond_m << " m beyond the road's edge";
    ++rails;
  }
  EXPECT_GT(rails, 100) << "the rail's faces and posts are upright";
}

TEST(GuardrailBank, ItsEndsAreClosedWhereAnotherBarrierBegins) {
  // Each guardrail run that is not the whole lap ends in two caps, the bank's cross-section: a
  // quad (two triangles) in the plane across the road at the run's first and last points.
  const Track track = shipped("hill_circuit");
  const SceneryLayout layout = layScenery(track);
  int runs = 0;
  for (const BarrierRun& r : layout.barriers) runs += r.kind == BarrierKind::Guardrail ? 1 : 0;
  ASSERT_GT(runs, 0);
  const Centerline walls = wallLine(track);
  const SceneryMeshes m = buildSceneryMeshes(track, layout);
  int caps = 0;
  for (const auto& t : m.opaque.triangles) {
    const Vec3 &a = m.opaque.vertices[t[0]], &b = m.opaque.vertices[t[1]], &c = m.opaque.vertices[t[2]];
    const int i = walls.nearest(a);
    const Vec3& tangent = walls[i].tangent;
    // All three corners in the plane through point i square to the road, and spread over more
    // than a metre across (a cap, not a post's side).
    const auto along = [&](const Vec3& v) {
      return (v.x - walls[i].position.x) * tangent.x + (v.y - walls[i].position.y) * tangent.y;
    };
    if (std::fabs(along(a)) > 1e-6 || std::fabs(along(b)) > 1e-6 || std::fabs(along(c)) > 1e-6) continue;
    if (std::hypot(a.x - c.x, a.y - c.y) < 1.0 && std::hypot(a.x - b.x, a.y - b.y) < 1.0) continue;
    ++caps;
  }
  EXPECT_EQ(caps, 2 * 2 * runs);
}

}  // namespace
}  // namespace redline
