#pragma once
// The screen outline of a convex solid seen through a perspective view, clipped at a near plane
// just in front of the eye (clip-space w ≥ 0.01 m). Shared by the occlusion culler and the
// skyline, which both need where a box covers the screen, including boxes reaching behind the eye.

#include <array>
#include <cstddef>
#include <span>

#include "render/mat4.h"

namespace redline {

/// The near plane the solids are clipped at (m of clip-space w): far nearer than any camera's
/// own, so it only keeps the divide finite.
inline constexpr double kClipNearW = 0.01;

struct ScreenPoint {
  double x = 0, y = 0;  ///< Pixels of the target, y up from the bottom.
};

/// Points whose convex hull is the solid's projection: the corners in front of the near plane,
/// and where the segments between corners cross it (clip space is affine in the world, so the
/// crossings interpolate; segments across the inside add points inside the hull). Empty when
/// the solid is wholly behind the plane. Fixed capacity (8 corners, 28 segments), since it runs
/// for every part box of every drawn chunk each frame.
struct ClippedOutline {
  std::array<ScreenPoint, 8 + 28> points;
  std::size_t size = 0;
  [[nodiscard]] const ScreenPoint* begin() const { return points.data(); }
  [[nodiscard]] const ScreenPoint* end() const { return points.data() + size; }
};
ClippedOutline clippedProjection(const Mat4& view_projection, std::span<const Vec3f, 8> corners, int width, int height);

}  // namespace redline
