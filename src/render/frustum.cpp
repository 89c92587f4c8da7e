#include "render/frustum.h"

#include <algorithm>

namespace redline {

void Aabb::add(Vec3f p) {
  low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
  high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
}

Frustum::Frustum(const Mat4& m) {
  for (int i = 0; i < 3; ++i) {
    for (int sign = 0; sign < 2; ++sign) {
      auto& p = planes_[static_cast<std::size_t>(2 * i + sign)];
      const float s = sign == 0 ? 1.0f : -1.0f;
      for (int c = 0; c < 4; ++c) p[static_cast<std::size_t>(c)] = m.at(3, c) + s * m.at(i, c);
    }
  }
}

bool Frustum::intersects(const Aabb& b) const {
  for (const auto& p : planes_) {
    const float x = p[0] >= 0 ? b.high.x : b.low.x;
    const float y = p[1] >= 0 ? b.high.y : b.low.y;
    const float z = p[2] >= 0 ? b.high.z : b.low.z;
    if (p[0] * x + p[1] * y + p[2] * z + p[3] < 0) return false;
  }
  return true;
}

}  // namespace redline
