#include "sim/track/spline.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {

Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 mul(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dist(const Vec3& a, const Vec3& b) {
  const Vec3 d = sub(a, b);
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

// Barry–Goldman pyramidal form of Catmull–Rom between p1 and p2 at t in [0, 1].
Vec3 catmullRom(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double u) {
  auto knot = [](double t, const Vec3& a, const Vec3& b) {
    return t + std::max(1e-6, std::sqrt(dist(a, b)));  // α = 0.5
  };
  const double t0 = 0, t1 = knot(t0, p0, p1), t2 = knot(t1, p1, p2), t3 = knot(t2, p2, p3);
  const double t = t1 + u * (t2 - t1);
  auto lerp = [](const Vec3& a, const Vec3& b, double ta, double tb, double tt) {
    return add(mul(a, (tb - tt) / (tb - ta)), mul(b, (tt - ta) / (tb - ta)));
  };
  const Vec3 a1 = lerp(p0, p1, t0, t1, t), a2 = lerp(p1, p2, t1, t2, t), a3 = lerp(p2, p3, t2, t3, t);
  const Vec3 b1 = lerp(a1, a2, t0, t2, t), b2 = lerp(a2, a3, t1, t3, t);
  return lerp(b1, b2, t1, t2, t);
}

// `count` points evenly spaced by arc length round the closed polyline `p`, the first at p[0]:
// for each, emit(seg, next, f), the point being f (0..1) of the way from p[seg] to p[next].
template <typename Emit>
void walkEvenly(const std::vector<Vec3>& p, int count, Emit emit) {
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) total += dist(p[i], p[(i + 1) % p.size()]);
  const double step = total / count;
  std::size_t seg = 0;
  double seg_start = 0;  // Arc length at the start of segment `seg`.
  for (int k = 0; k < count; ++k) {
    const double s = k * step;
    double seg_len = dist(p[seg], p[(seg + 1) % p.size()]);
    while (seg_start + seg_len < s && seg + 1 < p.size()) {
      seg_start += seg_len;
      ++seg;
      seg_len = dist(p[seg], p[(seg + 1) % p.size()]);
    }
    emit(seg, (seg + 1) % p.size(), seg_len > 0 ? (s - seg_start) / seg_len : 0);
  }
}

}  // namespace

std::vector<Vec3> sampleClosedSpline(const std::vector<Vec3>& c, int per_segment) {
  const std::size_t n = c.size();
  std::vector<Vec3> out;
  out.reserve(n * static_cast<std::size_t>(per_segment));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p0 = c[(i + n - 1) % n];
    const Vec3& p1 = c[i];
    const Vec3& p2 = c[(i + 1) % n];
    const Vec3& p3 = c[(i + 2) % n];
    for (int k = 0; k < per_segment; ++k) out.push_back(catmullRom(p0, p1, p2, p3, k / double(per_segment)));
  }
  return out;
}

std::vector<double> sampleClosedValues(const std::vector<double>& v, int per_segment) {
  const std::size_t n = v.size();
  std::vector<double> out;
  out.reserve(n * static_cast<std::size_t>(per_segment));
  for (std::size_t i = 0; i < n; ++i) {
    const double v0 = v[(i + n - 1) % n], v1 = v[i], v2 = v[(i + 1) % n], v3 = v[(i + 2) % n];
    const double lo = std::min({v0, v1, v2, v3}), hi = std::max({v0, v1, v2, v3});
    for (int k = 0; k < per_segment; ++k) {
      // p(u) = ½ [2 v1 + (v2 − v0) u + (2 v0 − 5 v1 + 4 v2 − v3) u² + (3 v1 − v0 − 3 v2 + v3) u³]
      const double u = k / double(per_segment);
      const double p = 0.5 * (2 * v1 + (v2 - v0) * u + (2 * v0 - 5 * v1 + 4 * v2 - v3) * u * u +
                              (3 * v1 - v0 - 3 * v2 + v3) * u * u * u);
      out.push_back(std::clamp(p, lo, hi));
    }
  }
  return out;
}

std::vector<double> resampleClosedValues(const std::vector<Vec3>& p, const std::vector<double>& values,
                                         int count) {
  // The walk of resampleClosed, so that value k belongs to its point k.
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count));
  walkEvenly(p, count, [&](std::size_t seg, std::size_t next, double f) {
    out.push_back(values[seg] + (values[next] - values[seg]) * f);
  });
  return out;
}

double closedLength(const std::vector<Vec3>& p) {
  double length = 0;
  for (std::size_t i = 0; i < p.size(); ++i) length += dist(p[i], p[(i + 1) % p.size()]);
  return length;
}

std::vector<Vec3> resampleClosed(const std::vector<Vec3>& p, int count) {
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(count));
  walkEvenly(p, count, [&](std::size_t seg, std::size_t next, double f) {
    out.push_back(add(p[seg], mul(sub(p[next], p[seg]), f)));
  });
  return out;
}

}  // namespace redline
