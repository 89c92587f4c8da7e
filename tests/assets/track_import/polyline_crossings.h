#pragma once
// Where a closed polyline crosses itself in plan view, for tests of imported centrelines: each
// pair of chords that properly intersect, with how far apart in height the two passes are there
// (a bridge's clearance, or ~0 where the road really crosses itself).

#include <cmath>
#include <vector>

#include "core/vec3.h"

namespace redline::test {

struct PolylineCrossing {
  int a = 0;  ///< Chord a -> a + 1.
  int b = 0;  ///< Chord b -> b + 1, b > a + 1.
  double dz_m = 0;  ///< |height of b's pass - a's| at the crossing.
};

inline std::vector<PolylineCrossing> polylineCrossings(const std::vector<Vec3>& p) {
  std::vector<PolylineCrossing> out;
  const int n = static_cast<int>(p.size());
  auto cross = [](double ax, double ay, double bx, double by) { return ax * by - ay * bx; };
  for (int i = 0; i < n; ++i) {
    const Vec3& a0 = p[i];
    const Vec3& a1 = p[(i + 1) % n];
    const double ax0 = std::min(a0.x, a1.x), ax1 = std::max(a0.x, a1.x);
    const double ay0 = std::min(a0.y, a1.y), ay1 = std::max(a0.y, a1.y);
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // Neighbours across the start line.
      const Vec3& b0 = p[j];
      const Vec3& b1 = p[(j + 1) % n];
      if (std::max(b0.x, b1.x) < ax0 || std::min(b0.x, b1.x) > ax1 || std::max(b0.y, b1.y) < ay0 ||
          std::min(b0.y, b1.y) > ay1) {
        continue;
      }
      const double rx = a1.x - a0.x, ry = a1.y - a0.y, sx = b1.x - b0.x, sy = b1.y - b0.y;
      const double denom = cross(rx, ry, sx, sy);
      if (denom == 0) continue;
      const double t = cross(b0.x - a0.x, b0.y - a0.y, sx, sy) / denom;
      const double u = cross(b0.x - a0.x, b0.y - a0.y, rx, ry) / denom;
      if (t < 0 || t >= 1 || u < 0 || u >= 1) continue;
      const double za = a0.z + t * (a1.z - a0.z);
      const double zb = b0.z + u * (b1.z - b0.z);
      out.push_back({i, j, std::fabs(zb - za)});
    }
  }
  return out;
}

}  // namespace redline::test
