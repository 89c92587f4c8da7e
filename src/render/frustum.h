#pragma once
// The six planes of a view-projection matrix (Gribb & Hartmann): for clip = M·p, a point is inside
// when −w ≤ x, y, z ≤ w, i.e. (row3 ± row_i)·p ≥ 0 for i = 0, 1, 2. A box is outside when its
// corner farthest along a plane's normal (the "positive vertex") is behind that plane.

#include <array>

#include "render/mat4.h"

namespace redline {

struct Aabb {
  Vec3f low{1e30f, 1e30f, 1e30f};
  Vec3f high{-1e30f, -1e30f, -1e30f};
  void add(Vec3f p);
  [[nodiscard]] Vec3f centre() const { return (low + high) * 0.5f; }
};

class Frustum {
 public:
  explicit Frustum(const Mat4& view_projection);
  /// False only when the box is certainly outside (conservative near the corners).
  [[nodiscard]] bool intersects(const Aabb& box) const;

 private:
  std::array<std::array<float, 4>, 6> planes_{};  // a·x + b·y + c·z + d ≥ 0 inside.
};

}  // namespace redline
