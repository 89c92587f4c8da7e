#pragma once
// Occlusion culling on the CPU, for a software rasteriser. From a street in the city most of the
// chunks inside the view frustum stand behind the buildings beside the road: on Greeble City
// about three chunks in four, with 42 to 64 % of the frustum's triangles and a third of the
// fragments that llvmpipe rasterises only for them to fail the depth test (measured with
// occlusion queries).
//
// The buildings' tiers (Track::occluders) are drawn into a coarse depth buffer, then each chunk's
// box is tested against it. The buffer is conservative, so that culling never removes a pixel:
// - a coarse pixel takes an occluder only where the occluder's outline covers the whole pixel
//   (not its centre alone), so a gap between two buildings stays open however narrow;
// - it takes the farthest depth the occluder's front surface has over that pixel;
// - a box is hidden only where its nearest corner is beyond the buffer at every pixel of its
//   screen rectangle.
// Depth is normalised device z (z/w in clip space), which grows with the distance along the view
// axis. On a plane it is affine in the screen position, and the front surface of a convex solid
// is the largest of its front faces' planes there (a ray enters the solid where it has crossed
// them all). That surface is a convex function of the screen position, so over a pixel it is
// largest at one of the pixel's corners: per face, the corner its gradient points to.

#include <array>
#include <span>
#include <vector>

#include "render/frustum.h"
#include "render/mat4.h"

namespace redline {

class OcclusionCuller {
 public:
  /// The coarse buffer's size: a fifth of 1280×720 by default, whatever the window's aspect.
  explicit OcclusionCuller(int width_px = 256, int height_px = 144);

  /// Starts a view: the buffer empty (nothing hides anything).
  void begin(const Mat4& view_projection);

  /// Draws an upright box, closed: corners 0–3 its bottom, counter-clockwise seen from above, and
  /// 4–7 the top above them in the same order. The part in front of the eye counts: it is clipped
  /// at the near plane, so that a building beside the camera, half behind it, still hides what
  /// its front part covers.
  void addBox(std::span<const Vec3f, 8> corners);

  /// True when every point of `box` is certainly hidden by what addSolid drew.
  [[nodiscard]] bool hidden(const Aabb& box) const;

  /// Boxes that covered at least one coarse pixel since begin().
  [[nodiscard]] int boxesDrawn() const { return boxes_drawn_; }


 private:
  int width_, height_;
  Mat4 view_projection_;
  std::array<double, 16> inverse_transpose_{};  ///< Of view_projection_: takes planes to clip space.
  std::vector<float> depth_;  ///< Per coarse pixel: the farthest depth of a box covering it wholly.
  int boxes_drawn_ = 0;
};

}  // namespace redline
