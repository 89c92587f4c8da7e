#pragma once
// Where a road passes over itself: which parts of the lap lie over or under another part, and the
// bridge that carries the upper pass (issue 18, item 3).
//
// Two points of the lap that are not neighbours along it and lie closer in plan than their two
// half widths (with 5 % to spare) are the same piece of ground twice. That is a crossing, and it
// is only a road if one pass is a bridge over the other: its surface at least
// kBridgeClearanceM above the lower one's. The figure is a road bridge's: the headroom over a
// road in the UK and German standards is about 5.1–5.3 m; 6 m surface to surface leaves
// 6 − kBridgeDeckM = 5.2 m under a deck 0.8 m deep (a slab deck of a ~30 m span is 0.7–1 m). It
// is also more than the 5 m collision walls of the lower road stand, so the deck's underside is
// clear of them.
//
// The bridge is what a driver on either level sees: the upper pass's deck (its underside and
// fascias, the visual walls on top as parapets), abutments and retaining walls where the upper
// pass stands above the ground beside the crossing, and piers outside the lower road's width.
// None of it is collision: the upper road's own surface and walls are the deck's collision, and
// nothing of the bridge stands within the lower road's walls.

#include <optional>
#include <vector>

#include "sim/track/centerline.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

inline constexpr double kBridgeClearanceM = 6.0;  ///< Upper surface over lower surface, the least (m).
inline constexpr double kBridgeDeckM = 0.8;        ///< The deck's depth under the upper surface (m).
// kLevelSeparationM (sim/track/centerline.h): a point this far above another pass's, close to it
// in plan, is over it.

/// Two points of the lap that overlap in plan without a bridge's clearance between them.
struct RoadOverlap {
  int i = 0, j = 0;          ///< Centerline indices, i < j.
  double height_gap_m = 0;   ///< |z_i − z_j| (m).
};

struct RoadCrossings {
  std::optional<RoadOverlap> refused;  ///< The first pair too close, if any.
  std::vector<char> over;   ///< Per point: the road here is a bridge over another pass.
  std::vector<char> under;  ///< Per point: another pass bridges over the road here.
  [[nodiscard]] bool any() const;
  /// The bridges: runs of points over another pass.
  [[nodiscard]] int bridges() const;
};

/// The crossings of a lap whose widest point is `widest_m` across.
RoadCrossings findCrossings(const Centerline& line, double widest_m);

/// The bridges' deck, abutments, retaining walls and piers (visual, one-sided, outward), standing
/// on ground at `ground_z_m`.
TriangleMesh bridgeStructures(const Centerline& line, const RoadCrossings& crossings, double ground_z_m);

}  // namespace redline
