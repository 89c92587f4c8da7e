#include "render/occlusion_culler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/clipped_projection.h"

namespace redline {

namespace {

// Coarse pixels a box's outline must overlap a pixel's edge by before it counts as covering it,
// against rounding in the projection.
constexpr double kEdgePx = 1e-3;
// Depth (normalised device z) a tested box must stand beyond the buffer by: the GPU draws the
// occluders in single precision, this class works in double.
constexpr double kDepthMargin = 1e-6;

struct Clip {
  double x, y, z, w;
};

Clip clip(const Mat4& m, Vec3f p) {
  const auto row = [&](int r) {
    return static_cast<double>(m.at(r, 0)) * p.x + static_cast<double>(m.at(r, 1)) * p.y +
           static_cast<double>(m.at(r, 2)) * p.z + static_cast<double>(m.at(r, 3));
  };
  return {row(0), row(1), row(2), row(3)};
}

// (m⁻¹)ᵀ in double, row-major, by Gauss–Jordan elimination with partial pivoting; zero if m is
// singular (then no box covers anything).
std::array<double, 16> inverseTranspose(const Mat4& m) {
  double a[4][8];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) a[r][c] = m.at(r, c), a[r][c + 4] = r == c ? 1 : 0;
  }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r) {
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    }
    if (std::fabs(a[pivot][c]) < 1e-12) return {};
    std::swap(a[c], a[pivot]);
    const double inv = 1.0 / a[c][c];
    for (double& v : a[c]) v *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
    }
  }
  std::array<double, 16> t{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) t[static_cast<std::size_t>(r * 4 + c)] = a[c][r + 4];
  }
  return t;
}

using Point = ScreenPoint;

double crossZ(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Andrew's monotone chain: the convex hull, counter-clockwise, without collinear points.
std::vector<Point> convexHull(std::vector<Point> p) {
  std::sort(p.begin(), p.end(), [](Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<Point> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && crossZ(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && crossZ(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// Where the horizontal line at `y` crosses the convex polygon: [low, high], or low > high if not.
void spanAt(const std::vector<Point>& poly, double y, double& low, double& high) {
  low = std::numeric_limits<double>::infinity();
  high = -low;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point a = poly[i], b = poly[(i + 1) % poly.size()];
    if ((y < a.y && y < b.y) || (y > a.y && y > b.y)) continue;
    if (a.y == b.y) {
      low = std::min({low, a.x, b.x});
      high = std::max({high, a.x, b.x});
      continue;
    }
    const double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
    low = std::min(low, x);
    high = std::max(high, x);
  }
}

// A face's depth over the buffer: depth = gx·x + gy·y + d at the pixel corner (x, y).
struct DepthPlane {
  double gx, gy, d;
};

}  // namespace

OcclusionCuller::OcclusionCuller(int width_px, int height_px)
    : width_(std::max(width_px, 1)), height_(std::max(height_px, 1)),
      depth_(static_cast<std::size_t>(width_ * height_), std::numeric_limits<float>::infinity()) {}

void OcclusionCuller::begin(const Mat4& view_projection) {
  view_projection_ = view_projection;
  inverse_transpose_ = inverseTranspose(view_projection);
  std::fill(depth_.begin(), depth_.end(), std::numeric_limits<float>::infinity());
  boxes_drawn_ = 0;
}

void OcclusionCuller::addBox(std::span<const Vec3f, 8> corners) {
  // The outline: the hull of the box clipped at the near plane.
  const ClippedOutline outline = clippedProjection(view_projection_, corners, width_, height_);
  const std::vector<Point> hull = convexHull({outline.begin(), outline.end()});
  if (hull.size() < 3) return;

  // The front faces' planes in device space. A world plane n·p = k, as (n, −k), is (M⁻¹)ᵀ(n, −k)
  // in clip space: a·x + b·y + c·z + d·w = 0, negative inside. Divided by w > 0, the face's
  // outward normal in device space is (a, b, c): it faces the eye (looking along +z) when c < 0,
  // and there z = −(a·x + b·y + d)/c.
  std::array<DepthPlane, 6> planes{};
  std::size_t front = 0;
  const auto face = [&](Vec3f p, Vec3f q, Vec3f r) {
    const Vec3f n = cross(q - p, r - p);  // Outward for corners counter-clockwise from outside.
    const double w4[4] = {n.x, n.y, n.z, -(static_cast<double>(n.x) * p.x + static_cast<double>(n.y) * p.y +
                                           static_cast<double>(n.z) * p.z)};
    double e[4];
    for (int row = 0; row < 4; ++row) {
      e[row] = 0;
      for (int k = 0; k < 4; ++k) e[row] += inverse_transpose_[static_cast<std::size_t>(row * 4 + k)] * w4[k];
    }
    if (!(e[2] < 0)) return;
    // Device x = 2·px/width − 1, y = 2·py/height − 1, in pixels of the buffer.
    const double ax = 2.0 / width_, ay = 2.0 / height_;
    planes[front++] = {-e[0] * ax / e[2], -e[1] * ay / e[2], -(e[3] - e[0] - e[1]) / e[2]};
  };
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t l = (k + 1) % 4;
    face(corners[k], corners[l], corners[l + 4]);  // Wall k: bottom edge k → l, seen from outside.
  }
  face(corners[4], corners[5], corners[6]);  // Roof.
  face(corners[0], corners[2], corners[1]);  // Floor, facing down.
  if (front == 0) return;
  // Per face, the pixel's corner where the plane is deepest: along the gradient's positive parts.
  for (std::size_t f = 0; f < front; ++f) planes[f].d += std::max(planes[f].gx, 0.0) + std::max(planes[f].gy, 0.0);

  double y_low = hull[0].y, y_high = hull[0].y;
  for (const Point& p : hull) y_low = std::min(y_low, p.y), y_high = std::max(y_high, p.y);
  const int row0 = std::max(0, static_cast<int>(std::floor(y_low)));
  const int row1 = std::min(height_ - 1, static_cast<int>(std::ceil(y_high)) - 1);
  bool covered = false;
  for (int j = row0; j <= row1; ++j) {
    // The outline's left edge is convex in y and its right edge concave, so what it covers of the
    // whole band between rows j and j + 1 is the overlap of its spans at the band's two edges.
    double l0 = 0, r0 = 0, l1 = 0, r1 = 0;
    spanAt(hull, j, l0, r0);
    spanAt(hull, j + 1, l1, r1);
    const double left = std::max(l0, l1) + kEdgePx, right = std::min(r0, r1) - kEdgePx;
    if (!(left < right)) continue;
    // Pixel i spans [i, i + 1].
    const int i0 = std::max(0, static_cast<int>(std::ceil(left)));
    const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(right)) - 1);
    for (int i = i0; i <= i1; ++i) {
      double deepest = -std::numeric_limits<double>::infinity();
      for (std::size_t f = 0; f < front; ++f) deepest = std::max(deepest, planes[f].gx * i + planes[f].gy * j + planes[f].d);
      float& d = depth_[static_cast<std::size_t>(j * width_ + i)];
      d = std::min(d, std::nextafter(static_cast<float>(deepest), std::numeric_limits<float>::infinity()));
      covered = true;
    }
  }
  if (covered) ++boxes_drawn_;
}

bool OcclusionCuller::hidden(const Aabb& box) const {
  double x_low = std::numeric_limits<double>::infinity(), x_high = -x_low, y_low = x_low, y_high = -x_low;
  double nearest = x_low;
  for (int k = 0; k < 8; ++k) {
    const Vec3f p{(k & 1) ? box.high.x : box.low.x, (k & 2) ? box.high.y : box.low.y,
                  (k & 4) ? box.high.z : box.low.z};
    const Clip c = clip(view_projection_, p);
    if (c.w < kClipNearW) return false;  // Round the eye: seen, whatever stands in front.
    const double x = (c.x / c.w * 0.5 + 0.5) * width_, y = (c.y / c.w * 0.5 + 0.5) * height_;
    x_low = std::min(x_low, x), x_high = std::max(x_high, x);
    y_low = std::min(y_low, y), y_high = std::max(y_high, y);
    nearest = std::min(nearest, c.z / c.w);
  }
  // Every pixel the box's screen rectangle touches, edges included; off the screen nothing needs
  // hiding.
  const int i0 = std::max(0, static_cast<int>(std::floor(x_low)));
  const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(x_high)));
  const int j0 = std::max(0, static_cast<int>(std::floor(y_low)));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(y_high)));
  if (i0 > i1 || j0 > j1) return false;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      if (!(depth_[static_cast<std::size_t>(j * width_ + i)] + kDepthMargin < nearest)) return false;
    }
  }
  return true;
}

}  // namespace redline
