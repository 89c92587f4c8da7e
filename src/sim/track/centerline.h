#pragma once
// The track model's spine (report 8.5): evenly spaced points around the lap at the centre of the
// road, in driving order. Each point knows its direction, its left side, its distance from the
// start line and the road's half width there. Finding the car's place is a search near where it
// was last tick, not a scan of every point.

#include <cmath>
#include <vector>

#include "core/vec3.h"

namespace redline {

/// The report used 1000 points; so does every Redline track.
inline constexpr int kCenterlinePoints = 1000;

/// Farther than this above or below a point's road surface (m), a car is not on the road there
/// but on another level of it (a bridge over it, or the road under one): half the least clearance
/// of a bridge (assets/road_crossings.h, 6 m), more than a car's centre of mass stands over its
/// road (~0.5 m) or a bump throws it.
inline constexpr double kLevelSeparationM = 3.0;

struct CenterlinePoint {
  Vec3 position;             ///< On the road surface (m).
  Vec3 tangent;              ///< Unit, direction of travel, in the ground plane.
  Vec3 left;                 ///< Unit, to the left of travel, in the ground plane.
  double distance_m = 0;     ///< From the start line along the centre (m).
  double half_width_m = 0;   ///< Half the road width (m).
  double curvature = 0;      ///< Signed, positive turning left (1/m).
  double banking_rad = 0;    ///< Cross slope, positive with the left edge higher (rad).

  /// Road surface height `left_m` to the left of the centre, with the banking (m).
  [[nodiscard]] double surfaceZ(double left_m) const { return position.z + left_m * std::tan(banking_rad); }
};

/// The corners of an axis-aligned box (m).
struct Extent {
  Vec3 low;
  Vec3 high;
};

class Centerline {
 public:
  Centerline() = default;
  /// From evenly spaced points around a closed lap, the first on the start line; `banking_rad`
  /// per point, or empty for a flat road.
  Centerline(const std::vector<Vec3>& points, double half_width_m,
             const std::vector<double>& banking_rad = {});
  /// The same with the road's half width per point (m), one per point: a road whose width
  /// varies round the lap, as a real circuit's does.
  Centerline(const std::vector<Vec3>& points, const std::vector<double>& half_width_m,
             const std::vector<double>& banking_rad = {});

  [[nodiscard]] int size() const { return static_cast<int>(points_.size()); }
  [[nodiscard]] const CenterlinePoint& operator[](int i) const { return points_[static_cast<std::size_t>(wrap(i))]; }
  [[nodiscard]] double length() const { return length_; }
  [[nodiscard]] int wrap(int i) const {
    const int n = size();
    if (i >= 0 && i < n) return i;  // The common case, without the two divisions.
    return ((i % n) + n) % n;
  }
  /// Signed index distance from `from` to `to` the short way round (-n/2, n/2].
  [[nodiscard]] int delta(int from, int to) const;

  /// Nearest point to `p` within `window` indices of `hint`, in 3-D, and on the car's level: a
  /// point whose road surface is more than kLevelSeparationM above or below `p` (the other pass
  /// at a bridge) comes after every point on `p`'s level, however close in plan.
  [[nodiscard]] int nearestNear(const Vec3& p, int hint, int window) const;
  /// Nearest point to `p` over the whole lap (for a car placed or lost).
  [[nodiscard]] int nearest(const Vec3& p) const;
  /// Distance of `p` to the left of the centre at point `i` (m; negative is right).
  [[nodiscard]] double lateralOffset(int i, const Vec3& p) const;
  /// Distance along the lap of `p` near point `i` (m, 0..length).
  [[nodiscard]] double lapDistance(int i, const Vec3& p) const;
  /// The box the centre line's points lie in (m).
  [[nodiscard]] Extent extent() const;

 private:
  std::vector<CenterlinePoint> points_;
  double length_ = 0;
};

}  // namespace redline
