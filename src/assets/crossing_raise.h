#pragma once
// A flat centreline that crosses itself, raised on a bridge (issue 18, item 3). The TUMFTM
// database has no elevations, and Suzuka's centreline crosses itself: as it stands the road
// would run through itself. Here the later pass in driving order from the start line (the
// higher index) is lifted at each crossing to kBridgeClearanceM over the earlier one, level
// wherever it is within the two half widths and a pier's room of the earlier pass in plan, and
// eased up to that height and down again by a cosine blend
//     z(s) = H (1 − cos(π s / L)) / 2,   0 ≤ s ≤ L,
// whose steepest grade, at s = L/2, is π H / (2 L). A ramp of L = π H / (2 g) therefore climbs at
// most g, and its slope and height are continuous with the level road at both ends (no kink for
// the spline through the points to overshoot). g is kDesignGrade, 5 %, under the 6 % the issue
// allows (the steepest an F1 circuit's road climbs is ~10 %, a motorway's ~4–6 %), the one
// per cent left for the builder's spline through the points; H = 6 m gives ramps of 188 m.

#include <utility>
#include <vector>

#include "core/vec3.h"

namespace redline {

inline constexpr double kDesignGrade = 0.05;  ///< The ramps' steepest grade by design (-).

/// One crossing raised: the earlier and later passes' control point indices where their
/// segments cross, and the bridge's height over the earlier pass (m).
struct RaisedCrossing {
  int earlier = 0, later = 0;
  double clearance_m = 0;
};

/// Every pair (i, j), i + 2 ≤ j, of the closed polyline's segments i → i + 1 and j → j + 1 that
/// cross in plan (strictly, at interior points), in order of i then j; the two segments that
/// meet at the start line are neighbours too.
std::vector<std::pair<int, int>> crossingPairs(const std::vector<Vec3>& points);

/// Lifts the later pass at each 2-D crossing of the closed, evenly spaced `points` (full road
/// widths `widths_m`, one per point), in place; the crossings it raised.
std::vector<RaisedCrossing> raiseCrossings(std::vector<Vec3>& points, const std::vector<double>& widths_m);

}  // namespace redline
