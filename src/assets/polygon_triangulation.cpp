#include "assets/polygon_triangulation.h"

#include <algorithm>
#include <cmath>

namespace redline {

namespace {

// What counts as zero for orient() on this polygon (m²): rounding on coordinates of a few km is
// about 1e-13 m, so orient's error is about 1e-13 × the polygon's size.
double tolerance(std::span<const Point2> polygon) {
  double size = 0;
  for (const Point2& p : polygon) size = std::max({size, std::fabs(p.x), std::fabs(p.y)});
  return 1e-12 * std::max(size * size, 1.0);
}

// Whether closed segments pq and rs meet.
bool segmentsMeet(Point2 p, Point2 q, Point2 r, Point2 s, double eps) {
  const double d1 = orient(p, q, r), d2 = orient(p, q, s);
  const double d3 = orient(r, s, p), d4 = orient(r, s, q);
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps))) {
    return true;  // A proper crossing.
  }
  // Touching: an end on the other segment.
  const auto on = [&](Point2 a, Point2 b, Point2 c, double d) {
    return std::fabs(d) <= eps && c.x >= std::min(a.x, b.x) - 1e-9 && c.x <= std::max(a.x, b.x) + 1e-9 &&
           c.y >= std::min(a.y, b.y) - 1e-9 && c.y <= std::max(a.y, b.y) + 1e-9;
  };
  return on(p, q, r, d1) || on(p, q, s, d2) || on(r, s, p, d3) || on(r, s, q, d4);
}

}  // namespace

double polygonArea(std::span<const Point2> polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

bool isSimplePolygon(std::span<const Point2> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  const double eps = tolerance(polygon);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = polygon[i], b = polygon[(i + 1) % n];
    if (a.x == b.x && a.y == b.y) return false;  // A repeated corner: an edge of no length.
    // Neighbours share a corner; they must not fold back along each other.
    const Point2 c = polygon[(i + 2) % n];
    if (std::fabs(orient(a, b, c)) <= eps && (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) < 0) return false;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // The last edge and the first are neighbours.
      if (segmentsMeet(a, b, polygon[j], polygon[(j + 1) % n], eps)) return false;
    }
  }
  return true;
}

std::optional<std::vector<std::array<std::uint32_t, 3>>> triangulatePolygon(std::span<const Point2> polygon) {
  const double area = polygonArea(polygon);
  const double eps = tolerance(polygon);
  if (polygon.size() < 3 || area <= eps || !isSimplePolygon(polygon)) return std::nullopt;
  std::vector<std::uint32_t> ring(polygon.size());
  for (std::uint32_t i = 0; i < ring.size(); ++i) ring[i] = i;
  std::vector<std::array<std::uint32_t, 3>> out;
  out.reserve(polygon.size() - 2);
  double covered = 0;
  std::size_t at = 0;  // Where the search for the next ear starts: round the ring, not always at 0.
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
      const std::size_t i = (at + k) % ring.size();
      const std::uint32_t ia = ring[(i + ring.size() - 1) % ring.size()], ib = ring[i], ic = ring[(i + 1) % ring.size()];
      const Point2 a = polygon[ia], b = polygon[ib], c = polygon[ic];
      const double turn = orient(a, b, c);
      if (turn <= eps) continue;  // Reflex or straight: not an ear.
      // An ear holds no other corner, not even on its sides: one on the diagonal ac would be a
      // T-junction.
      const bool empty = std::none_of(ring.begin(), ring.end(), [&](std::uint32_t v) {
        if (v == ia || v == ib || v == ic) return false;
        const Point2 p = polygon[v];
        return orient(a, b, p) >= -eps && orient(b, c, p) >= -eps && orient(c, a, p) >= -eps;
      });
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      covered += 0.5 * turn;
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      at = i;
      clipped = true;
    }
    if (!clipped) {
      // What is left may be corners on one line (no area, nothing to cover); anything else is a
      // polygon this method could not take apart.
      std::vector<Point2> rest;
      for (std::uint32_t v : ring) rest.push_back(polygon[v]);
      if (std::fabs(polygonArea(rest)) <= eps * static_cast<double>(rest.size())) break;
      return std::nullopt;
    }
  }
  if (ring.size() == 3) {
    const double turn = orient(polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]);
    if (turn > eps) {
      out.push_back({ring[0], ring[1], ring[2]});
      covered += 0.5 * turn;
    }
  }
  if (std::fabs(covered - area) > 1e-9 * area + eps * static_cast<double>(polygon.size())) return std::nullopt;
  return out;
}

}  // namespace redline
