#include "render/skyline.h"

#include <algorithm>
#include <cmath>

namespace redline {

namespace {

// Pixels the smoothing pass reads round a pixel (its four neighbours), and one for rounding.
constexpr int kMarginPx = 2;
// Corners nearer than this along the view axis (m of clip-space w) project unboundedly.
constexpr double kNearW = 0.01;

}  // namespace

Skyline::Skyline(int bands) : top_(static_cast<std::size_t>(std::max(bands, 1)), 0) {}

void Skyline::begin(const Mat4& view_projection, int width, int height) {
  view_projection_ = view_projection;
  width_ = width, height_ = height;
  std::fill(top_.begin(), top_.end(), 0);
}

void Skyline::addRect(int x0, int y0, int x1, int y1) {
  if (x1 <= x0 || y1 <= y0) return;
  const int top = std::min(height_, y1 + kMarginPx);
  for (int b = 0; b < bands(); ++b) {
    if (bandX1(b) <= x0 - kMarginPx || bandX0(b) >= x1 + kMarginPx) continue;
    top_[static_cast<std::size_t>(b)] = std::max(top_[static_cast<std::size_t>(b)], top);
  }
}

void Skyline::addBox(const Aabb& box) {
  // The box clipped at the near plane projects inside the corners in front and the points where
  // the segments between corners cross the plane (clip space is affine in the world).
  struct Clip {
    double x, y, w;
  };
  Clip c[8];
  for (int k = 0; k < 8; ++k) {
    const Vec3f p{(k & 1) ? box.high.x : box.low.x, (k & 2) ? box.high.y : box.low.y, (k & 4) ? box.high.z : box.low.z};
    const auto row = [&](int r) {
      return static_cast<double>(view_projection_.at(r, 0)) * p.x + static_cast<double>(view_projection_.at(r, 1)) * p.y +
             static_cast<double>(view_projection_.at(r, 2)) * p.z + static_cast<double>(view_projection_.at(r, 3));
    };
    c[k] = {row(0), row(1), row(3)};
  }
  double x_low = 1e300, x_high = -1e300, y_high = -1e300, y_low = 1e300;
  const auto add = [&](double x, double y, double w) {
    const double sx = (x / w * 0.5 + 0.5) * width_, sy = (y / w * 0.5 + 0.5) * height_;
    x_low = std::min(x_low, sx), x_high = std::max(x_high, sx);
    y_low = std::min(y_low, sy), y_high = std::max(y_high, sy);
  };
  for (int i = 0; i < 8; ++i) {
    if (c[i].w >= kNearW) add(c[i].x, c[i].y, c[i].w);
    for (int j = i + 1; j < 8; ++j) {
      if ((c[i].w - kNearW) * (c[j].w - kNearW) >= 0) continue;
      const double t = (kNearW - c[i].w) / (c[j].w - c[i].w);
      add(c[i].x + t * (c[j].x - c[i].x), c[i].y + t * (c[j].y - c[i].y), kNearW);
    }
  }
  if (x_high < x_low) return;                                                   // Wholly behind the eye.
  if (x_high < 0 || x_low > width_ || y_high < 0 || y_low > height_) return;  // Off the screen.
  const auto clampPx = [](double v, int hi) { return static_cast<int>(std::clamp(v, -1.0, hi + 1.0)); };
  addRect(clampPx(std::floor(x_low), width_), clampPx(std::floor(y_low), height_), clampPx(std::ceil(x_high), width_),
          clampPx(std::ceil(y_high), height_));
}

}  // namespace redline
