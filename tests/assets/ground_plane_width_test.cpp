// The ground's cut-out under a road whose width varies: it follows each point's own edge.

#include <gtest/gtest.h>

#include <cmath>

#include "assets/ground_plane.h"

namespace redline {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A ring of radius 150 m whose half width swings between 4 and 10 m three times round.
Centerline ring() {
  std::vector<Vec3> points;
  std::vector<double> half;
  for (int i = 0; i < kCenterlinePoints; ++i) {
    const double a = 2 * kPi * i / kCenterlinePoints;
    points.push_back({37 + 150 * std::cos(a), -13 + 150 * std::sin(a), 0});
    half.push_back(7 + 3 * std::sin(3 * a));
  }
  return Centerline(points, half);
}

int coverings(const TriangleMesh& mesh, double x, double y) {
  int n = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &p = mesh.vertices[t[0]], &q = mesh.vertices[t[1]], &u = mesh.vertices[t[2]];
    const auto side = [&](const Vec3& a, const Vec3& c) { return (c.x - a.x) * (y - a.y) - (c.y - a.y) * (x - a.x); };
    n += side(p, q) > 0 && side(q, u) > 0 && side(u, p) > 0 ? 1 : 0;
  }
  return n;
}

}  // namespace

TEST(GroundPlaneWidth, TheHoleFollowsEachPointsEdge) {
  const Centerline line = ring();
  GroundPlaneSettings s;
  s.z_m = -0.05;
  s.hole_follows_road = true;
  s.hole_inset_m = 1.0;  // Under the kerbs, as the builder cuts it.
  const TriangleMesh mesh = groundPlane(line, s, {0.2f, 0.5f, 0.2f});
  for (int i = 0; i < line.size(); i += 25) {
    const CenterlinePoint& p = line[i];
    const double edge = p.half_width_m - s.hole_inset_m;
    for (const double side : {1.0, -1.0}) {
      const auto at = [&](double left_m) {
        return coverings(mesh, p.position.x + p.left.x * side * left_m, p.position.y + p.left.y * side * left_m);
      };
      EXPECT_EQ(at(0), 0) << "ground over the centre at point " << i;
      EXPECT_EQ(at(edge - 0.3), 0) << "ground over the road at point " << i << ", half width " << p.half_width_m;
      EXPECT_EQ(at(edge + 0.3), 1) << "no ground beyond the road at point " << i << ", half width " << p.half_width_m;
    }
  }
}

}  // namespace redline
