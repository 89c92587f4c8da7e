#pragma once
// What the procedural builder sweeps the road along: control points in driving order with the
// road's full width and banking at each, from a spec's points or from its TUMFTM file.

#include <vector>

#include "core/error.h"
#include "core/vec3.h"
#include "assets/track_spec.h"

namespace redline {

struct RoadControls {
  std::vector<Vec3> points;          ///< z is elevation (m).
  std::vector<double> widths_m;      ///< Full road width per point (m).
  std::vector<double> banking_deg;   ///< Per point, left edge up; empty for a flat road.
  /// Dense points from a measured file (TUMFTM): banking interpolated along the spline. A spec's
  /// few hand-placed points keep the linear interpolation they were built with.
  bool measured = false;
};

/// The spec's controls; a TUMFTM file's errors name the file, line and column.
Result<RoadControls> roadControls(const TrackSpec& spec);

}  // namespace redline
