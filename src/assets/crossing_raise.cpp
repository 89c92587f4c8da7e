#include "assets/crossing_raise.h"

#include <algorithm>
#include <cmath>

#include "assets/road_crossings.h"

namespace redline {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Beyond the two half widths, the level deck goes on in plan this far (m): the builder's room
// for the piers (road_crossings.cpp's margin) and a metre more.
constexpr double kLevelBeyondM = 3.0;
// How far along the earlier pass, either side of the crossing, is searched for the points the
// deck passes over (m): more than the widest roads' crossing at a shallow angle.
constexpr double kSearchM = 300.0;

// Whether segments p0-p1 and q0-q1 cross in plan (strictly, at interior points).
bool cross2d(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  auto side = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  const double d1 = side(q0, q1, p0), d2 = side(q0, q1, p1), d3 = side(p0, p1, q0), d4 = side(p0, p1, q1);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

}  // namespace

// A sweep along x: only segments whose x extents overlap are tested, so a lap of n points costs
// about n times the few segments beside each one, not the n²/2 pairs (a fuzzed 23-row file whose one stray
// row stretched the lap to 45 km took a second to refuse with the double loop).
std::vector<std::pair<int, int>> crossingPairs(const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  struct SegmentBox {
    double x0, x1, y0, y1;
    int i;
  };
  std::vector<SegmentBox> segments;
  segments.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec3& a = points[static_cast<std::size_t>(i)];
    const Vec3& b = points[static_cast<std::size_t>((i + 1) % n)];
    segments.push_back({std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y), i});
  }
  std::sort(segments.begin(), segments.end(), [](const SegmentBox& a, const SegmentBox& b) {
    return a.x0 < b.x0 || (a.x0 == b.x0 && a.i < b.i);
  });
  std::vector<std::pair<int, int>> found;
  std::vector<const SegmentBox*> active;
  for (const SegmentBox& s : segments) {
    active.erase(std::remove_if(active.begin(), active.end(), [&](const SegmentBox* a) { return a->x1 < s.x0; }),
                 active.end());
    for (const SegmentBox* a : active) {
      if (a->y1 < s.y0 || s.y1 < a->y0) continue;
      const int i = std::min(a->i, s.i), j = std::max(a->i, s.i);
      if (j < i + 2 || (i == 0 && j == n - 1)) continue;  // Neighbours, also across the start line.
      const Vec3& p0 = points[static_cast<std::size_t>(i)];
      const Vec3& p1 = points[static_cast<std::size_t>((i + 1) % n)];
      const Vec3& q0 = points[static_cast<std::size_t>(j)];
      const Vec3& q1 = points[static_cast<std::size_t>((j + 1) % n)];
      if (cross2d(p0, p1, q0, q1)) found.emplace_back(i, j);
    }
    active.push_back(&s);
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::vector<RaisedCrossing> raiseCrossings(std::vector<Vec3>& points, const std::vector<double>& widths_m) {
  const int n = static_cast<int>(points.size());
  std::vector<RaisedCrossing> raised;
  if (n < 4) return raised;
  auto wrap = [n](int i) { return ((i % n) + n) % n; };
  auto P = [&](int i) -> Vec3& { return points[static_cast<std::size_t>(wrap(i))]; };
  auto half = [&](int i) { return 0.5 * widths_m[static_cast<std::size_t>(wrap(i))]; };
  double length = 0;
  for (int i = 0; i < n; ++i) length += std::hypot(P(i + 1).x - P(i).x, P(i + 1).y - P(i).y);
  const double spacing = length / n;
  const int search = static_cast<int>(std::ceil(kSearchM / spacing));

  const std::vector<std::pair<int, int>> found = crossingPairs(points);
  const std::vector<Vec3> flat = points;  // The passes as they were, for every crossing's search.
  for (const std::pair<int, int>& crossing : found) {
    // Plain names, not a structured binding: the lambdas below use them, which clang 14 (the
    // fuzz build) does not allow of a binding.
    const int i = crossing.first, j = crossing.second;
    // The later pass's points over the earlier pass: within the two half widths and the margin.
    double lower_z = -1e18;
    auto over = [&](int k) {
      const Vec3& p = flat[static_cast<std::size_t>(wrap(k))];
      bool near = false;
      for (int m = i - search; m <= i + search; ++m) {
        const Vec3& q = flat[static_cast<std::size_t>(wrap(m))];
        if (std::hypot(p.x - q.x, p.y - q.y) < half(k) + half(m) + kLevelBeyondM) {
          near = true;
          lower_z = std::max(lower_z, q.z);
        }
      }
      return near;
    };
    int first = j, last = j + 1;
    while (over(first - 1) && j - first < search) --first;
    while (over(last + 1) && last - j < search) ++last;
    over(first);
    over(last);
    const double height_m = lower_z + kBridgeClearanceM;
    const double rise_m = height_m - std::min(flat[static_cast<std::size_t>(wrap(first))].z,
                                              flat[static_cast<std::size_t>(wrap(last))].z);
    const double ramp_m = kPi * std::max(rise_m, 0.0) / (2 * kDesignGrade);
    const int ramp = static_cast<int>(std::ceil(ramp_m / spacing));
    auto lift = [&](int k, double z) { P(k).z = std::max(P(k).z, z); };
    for (int k = first; k <= last; ++k) lift(k, height_m);
    for (int s = 1; s <= ramp; ++s) {
      // s points beyond the level deck: the blend from the road's own height up to the deck's.
      const double blend = 0.5 * (1 + std::cos(kPi * s / ramp));
      const Vec3& before = flat[static_cast<std::size_t>(wrap(first - s))];
      const Vec3& after = flat[static_cast<std::size_t>(wrap(last + s))];
      lift(first - s, before.z + (height_m - before.z) * blend);
      lift(last + s, after.z + (height_m - after.z) * blend);
    }
    raised.push_back({i, wrap(j), height_m - lower_z});
  }
  return raised;
}

}  // namespace redline
