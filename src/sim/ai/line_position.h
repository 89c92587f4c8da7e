#pragma once
// Where the car is, as the AI reads it: its centerline point, how far it is across the road and
// the spacing of the points (for turning distances ahead into points ahead).

#include <cstddef>

#include "core/vec3.h"
#include "sim/track/centerline.h"

namespace redline {

struct LinePosition {
  int index = 0;             ///< The car's centerline point (its TrackProgress's).
  std::size_t here = 0;      ///< The same, wrapped into [0, n).
  double lateral_m = 0;      ///< Left of the centre (m).
  double spacing_m = 0;      ///< Mean distance between centerline points (m).
};

LinePosition locateOnLine(const Centerline& c, int index, const Vec3& position);

/// How many centerline points `distance_m` of road spans, to the nearest.
int pointsIn(const LinePosition& at, double distance_m);

}  // namespace redline
