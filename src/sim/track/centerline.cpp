#include "sim/track/centerline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace redline {
namespace {

double dist2(const Vec3& a, const Vec3& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// Added to the squared distance of a point on another level than the car's (m²): a kilometre,
// farther than any point of the window on the car's own level, so that among points all on
// another level (a car thrown into the air) the nearest still wins.
constexpr double kOtherLevelM2 = 1e6;

Vec3 unit2d(double x, double y) {
  const double n = std::hypot(x, y);
  return n > 0 ? Vec3{x / n, y / n, 0} : Vec3{1, 0, 0};
}

}  // namespace

Centerline::Centerline(const std::vector<Vec3>& p, double half_width_m,
                       const std::vector<double>& banking_rad)
    : Centerline(p, std::vector<double>(p.size(), half_width_m), banking_rad) {}

Centerline::Centerline(const std::vector<Vec3>& p, const std::vector<double>& half_width_m,
                       const std::vector<double>& banking_rad) {
  const std::size_t n = p.size();
  points_.resize(n);
  double distance = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& prev = p[(i + n - 1) % n];
    const Vec3& next = p[(i + 1) % n];
    CenterlinePoint& c = points_[i];
    c.position = p[i];
    c.tangent = unit2d(next.x - prev.x, next.y - prev.y);
    c.left = {-c.tangent.y, c.tangent.x, 0};
    c.half_width_m = i < half_width_m.size() ? half_width_m[i] : 0.0;
    c.banking_rad = i < banking_rad.size() ? banking_rad[i] : 0.0;
    c.distance_m = distance;
    distance += std::sqrt(dist2(p[i], next));
  }
  length_ = distance;
  // Signed curvature from the turn of the tangent over the two half segments either side.
  for (std::size_t i = 0; i < n; ++i) {
    const CenterlinePoint& a = points_[(i + n - 1) % n];
    const CenterlinePoint& b = points_[(i + 1) % n];
    const double turn = std::atan2(a.tangent.x * b.tangent.y - a.tangent.y * b.tangent.x,
                                   a.tangent.x * b.tangent.x + a.tangent.y * b.tangent.y);
    const double span = std::sqrt(dist2(a.position, b.position));
    points_[i].curvature = span > 0 ? turn / span : 0;
  }
}

int Centerline::delta(int from, int to) const {
  const int n = size();
  int d = wrap(to) - wrap(from);
  if (d > n / 2) d -= n;
  if (d <= -n / 2) d += n;
  return d;
}

int Centerline::nearestNear(const Vec3& p, int hint, int window) const {
  int best = wrap(hint);
  double best_d = std::numeric_limits<double>::max();
  // The points wrap(hint - window) .. wrap(hint + window) in that order, stepping the index
  // rather than wrapping each one (two integer divisions a point).
  const int n = size();
  int i = wrap(hint - window);
  for (int k = -window; k <= window; ++k) {
    const CenterlinePoint& q = points_[static_cast<std::size_t>(i)];
    double d = dist2(q.position, p);
    // The other level at a crossing: only when the centre is that far off, the banked surface
    // under the car (a steeply banked edge stands metres over the centre).
    if (std::fabs(p.z - q.position.z) > kLevelSeparationM &&
        std::fabs(p.z - q.surfaceZ(lateralOffset(i, p))) > kLevelSeparationM) {
      d += kOtherLevelM2;
    }
    if (d < best_d) {
      best_d = d;
      best = i;
    }
    if (++i == n) i = 0;
  }
  return best;
}

int Centerline::nearest(const Vec3& p) const { return nearestNear(p, 0, size() / 2); }

Extent Centerline::extent() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Extent e{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  for (const CenterlinePoint& point : points_) {
    const Vec3& p = point.position;
    e.low = {std::min(e.low.x, p.x), std::min(e.low.y, p.y), std::min(e.low.z, p.z)};
    e.high = {std::max(e.high.x, p.x), std::max(e.high.y, p.y), std::max(e.high.z, p.z)};
  }
  return e;
}

double Centerline::lateralOffset(int i, const Vec3& p) const {
  const CenterlinePoint& c = (*this)[i];
  return (p.x - c.position.x) * c.left.x + (p.y - c.position.y) * c.left.y;
}

double Centerline::lapDistance(int i, const Vec3& p) const {
  const CenterlinePoint& c = (*this)[i];
  double s = c.distance_m + (p.x - c.position.x) * c.tangent.x + (p.y - c.position.y) * c.tangent.y;
  if (s < 0) s += length_;
  if (s >= length_) s -= length_;
  return s;
}

}  // namespace redline
