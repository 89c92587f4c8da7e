#include "render/skyline.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/clipped_projection.h"

namespace redline {

namespace {

// Pixels the smoothing pass reads round a pixel (its four neighbours), and one for rounding.
constexpr int kMarginPx = 2;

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
  std::array<Vec3f, 8> corners;
  for (std::size_t k = 0; k < 8; ++k) {
    corners[k] = {(k & 1) ? box.high.x : box.low.x, (k & 2) ? box.high.y : box.low.y, (k & 4) ? box.high.z : box.low.z};
  }
  double x_low = 1e300, x_high = -1e300, y_high = -1e300, y_low = 1e300;
  for (const ScreenPoint& p : clippedProjection(view_projection_, corners, width_, height_)) {
    x_low = std::min(x_low, p.x), x_high = std::max(x_high, p.x);
    y_low = std::min(y_low, p.y), y_high = std::max(y_high, p.y);
  }
  if (x_high < x_low) return;                                                   // Wholly behind the eye.
  if (x_high < 0 || x_low > width_ || y_high < 0 || y_low > height_) return;  // Off the screen.
  const auto clampPx = [](double v, int hi) { return static_cast<int>(std::clamp(v, -1.0, hi + 1.0)); };
  addRect(clampPx(std::floor(x_low), width_), clampPx(std::floor(y_low), height_), clampPx(std::ceil(x_high), width_),
          clampPx(std::ceil(y_high), height_));
}

}  // namespace redline
