#pragma once
// When a car has left the walled road: over a wall, or thrown higher above the road than the walls
// stand. Bullet can throw a car that way (at ~335 km/h on Hill Circuit a car was thrown 9–10 m up,
// cleared the 5 m wall and came back 161 m away), and a lap driven partly outside the walls must
// not count. The headless race and the game's session use this one rule, as they do StuckWatch,
// so that a session re-simulates exactly.

#include <cmath>

#include "core/vec3.h"
#include "sim/track/centerline.h"

namespace redline {

struct TrackLimits {
  /// How far past the road's edge the centre of mass may be before the car has crossed the wall
  /// (m): the wall stands at the edge, and a car pressed against it leans its body over the top
  /// by well under a metre; two leave room for a car climbing the wall and falling back.
  static constexpr double kBeyondEdgeM = 2.0;

  /// True when a car whose centre of mass is at `position`, nearest centre-line point `index`,
  /// is outside the walls of a road whose walls are `wall_height_m` high and stand `runoff_m`
  /// beyond its edges.
  [[nodiscard]] static bool outside(const Centerline& line, int index, const Vec3& position, double wall_height_m,
                                    double runoff_m = 0) {
    const CenterlinePoint& p = line[index];
    const double left_m = line.lateralOffset(index, position);
    if (std::fabs(left_m) > p.half_width_m + runoff_m + kBeyondEdgeM) return true;
    return position.z - p.surfaceZ(left_m) > wall_height_m;
  }
};

}  // namespace redline
