#include "render/clipped_projection.h"

namespace redline {

namespace {

struct Clip {
  double x, y, w;
};

}  // namespace

ClippedOutline clippedProjection(const Mat4& m, std::span<const Vec3f, 8> corners, int width, int height) {
  std::array<Clip, 8> c;
  for (std::size_t k = 0; k < 8; ++k) {
    const Vec3f& p = corners[k];
    const auto row = [&](int r) {
      return static_cast<double>(m.at(r, 0)) * p.x + static_cast<double>(m.at(r, 1)) * p.y +
             static_cast<double>(m.at(r, 2)) * p.z + static_cast<double>(m.at(r, 3));
    };
    c[k] = {row(0), row(1), row(3)};
  }
  ClippedOutline out;
  const auto add = [&](double x, double y, double w) {
    out.points[out.size++] = {(x / w * 0.5 + 0.5) * width, (y / w * 0.5 + 0.5) * height};
  };
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].w >= kClipNearW) add(c[i].x, c[i].y, c[i].w);
    for (std::size_t j = i + 1; j < c.size(); ++j) {
      if ((c[i].w - kClipNearW) * (c[j].w - kClipNearW) >= 0) continue;
      const double t = (kClipNearW - c[i].w) / (c[j].w - c[i].w);
      add(c[i].x + t * (c[j].x - c[i].x), c[i].y + t * (c[j].y - c[i].y), kClipNearW);
    }
  }
  return out;
}

}  // namespace redline
