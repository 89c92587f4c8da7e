#include "assets/road_surface_check.h"

#include <algorithm>
#include <cmath>

namespace redline {

int firstPointWithoutSurface(const Centerline& line, const TriangleMesh& mesh, int samples, double tolerance_m) {
  struct Sample {
    double x, y, z;
    int index;
    bool found = false;
  };
  std::vector<Sample> points;
  for (int k = 0; k < samples; ++k) {
    const int i = k * line.size() / samples;
    points.push_back({line[i].position.x, line[i].position.y, line[i].position.z, i});
  }
  // Sorted by x, so that each triangle meets only the samples inside its box's x range: one pass
  // over the mesh, however many triangles it has.
  std::sort(points.begin(), points.end(), [](const Sample& a, const Sample& b) { return a.x < b.x; });
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const double x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
    const double y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
    auto it = std::lower_bound(points.begin(), points.end(), x0, [](const Sample& s, double x) { return s.x < x; });
    for (; it != points.end() && it->x <= x1; ++it) {
      if (it->found || it->y < y0 || it->y > y1) continue;
      // Barycentric coordinates of the sample in the triangle's plan view; the surface's height
      // there from the same weights.
      const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
      if (std::fabs(d) < 1e-12) continue;  // Seen edge on from above: a wall, not a surface.
      const double u = ((b.y - c.y) * (it->x - c.x) + (c.x - b.x) * (it->y - c.y)) / d;
      const double v = ((c.y - a.y) * (it->x - c.x) + (a.x - c.x) * (it->y - c.y)) / d;
      const double w = 1 - u - v;
      if (u < -1e-9 || v < -1e-9 || w < -1e-9) continue;
      const double z = u * a.z + v * b.z + w * c.z;
      if (std::fabs(z - it->z) <= tolerance_m) it->found = true;
    }
  }
  int first = -1;
  for (const Sample& s : points) {
    if (!s.found && (first < 0 || s.index < first)) first = s.index;
  }
  return first;
}

}  // namespace redline
