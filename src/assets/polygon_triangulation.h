#pragma once
// Triangles covering a simple polygon in the plane, by ear clipping (Eberly, "Triangulation by
// Ear Clipping", 2002). For the ground's pieces round the road (ground_plane.h): a few dozen
// corners each, so the O(n³) worst case is microseconds.
//
// Every corner given is a corner of some triangle: none is dropped as collinear, since a corner
// on a straight edge is where a neighbouring piece's triangles meet this one's, and leaving it
// out would open a T-junction there (a crack a pixel wide where the rasteriser rounds the two
// sides' edges differently).

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace redline {

struct Point2 {
  double x = 0;  ///< (m)
  double y = 0;  ///< (m)
};

/// Twice the signed area of triangle a, b, c: positive when it turns counter-clockwise (m²).
[[nodiscard]] inline double orient(Point2 a, Point2 b, Point2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Signed area of a closed polygon: positive when counter-clockwise (m²).
[[nodiscard]] double polygonArea(std::span<const Point2> polygon);

/// Whether no two edges of the closed polygon cross or touch, other than neighbours at their
/// shared corner.
[[nodiscard]] bool isSimplePolygon(std::span<const Point2> polygon);

/// Counter-clockwise triangles (indices into `polygon`) whose union is the polygon, for a simple
/// polygon given counter-clockwise; nothing if it is not one (crossing edges, clockwise, or
/// no area).
[[nodiscard]] std::optional<std::vector<std::array<std::uint32_t, 3>>> triangulatePolygon(
    std::span<const Point2> polygon);

}  // namespace redline
