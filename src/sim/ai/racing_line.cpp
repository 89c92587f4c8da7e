#include "sim/ai/racing_line.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {

Vec3 at(const Centerline& line, int i, double offset) {
  const CenterlinePoint& p = line[i];
  return {p.position.x + p.left.x * offset, p.position.y + p.left.y * offset, p.position.z};
}

}  // namespace

RacingLine computeRacingLine(const Centerline& line, double margin_m, int iterations) {
  const int n = line.size();
  RacingLine r;
  r.margin_m = margin_m;
  r.offset_m.assign(static_cast<std::size_t>(n), 0.0);
  for (int it = 0; it < iterations; ++it) {
    for (int i = 0; i < n; ++i) {
      const Vec3 a = at(line, i - 1, r.offset_m[static_cast<std::size_t>(line.wrap(i - 1))]);
      const Vec3 b = at(line, i + 1, r.offset_m[static_cast<std::size_t>(line.wrap(i + 1))]);
      const CenterlinePoint& p = line[i];
      const double mid_x = 0.5 * (a.x + b.x) - p.position.x;
      const double mid_y = 0.5 * (a.y + b.y) - p.position.y;
      const double limit = std::max(0.0, p.half_width_m - margin_m);
      r.offset_m[static_cast<std::size_t>(i)] =
          std::clamp(mid_x * p.left.x + mid_y * p.left.y, -limit, limit);
    }
  }
  r.points.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r.points[static_cast<std::size_t>(i)] = at(line, i, r.offset_m[static_cast<std::size_t>(i)]);
  r.curvature.resize(static_cast<std::size_t>(n));
  r.step_m.resize(static_cast<std::size_t>(n));
  // Curvature of the circle through points i−k, i, i+k: κ = 2·sin(turn)/chord, smoothed by k.
  constexpr int k = 3;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = r.points[static_cast<std::size_t>(line.wrap(i - k))];
    const Vec3& p = r.points[static_cast<std::size_t>(i)];
    const Vec3& b = r.points[static_cast<std::size_t>(line.wrap(i + k))];
    const double ux = p.x - a.x, uy = p.y - a.y, vx = b.x - p.x, vy = b.y - p.y;
    const double cross = ux * vy - uy * vx;
    const double denom = std::hypot(ux, uy) * std::hypot(vx, vy) * std::hypot(b.x - a.x, b.y - a.y);
    r.curvature[static_cast<std::size_t>(i)] = denom > 0 ? 2 * cross / denom : 0;
    const Vec3& next = r.points[static_cast<std::size_t>(line.wrap(i + 1))];
    r.step_m[static_cast<std::size_t>(i)] = std::hypot(next.x - p.x, next.y - p.y);
  }
  r.speed_mps.assign(static_cast<std::size_t>(n), 0.0);
  return r;
}

}  // namespace redline
