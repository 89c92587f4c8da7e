#pragma once
// Builds a Track from its spec (report 5.1–5.2): the closed spline is sampled into the 1000-point
// centerline; the road is swept along it and walls are extruded at both edges into the collision
// mesh; the visual mesh is built separately over the same centerline — road with kerbs, walls
// lower than the collision walls, and the ground — so the two lie exactly on top of each other.

#include "core/error.h"
#include "assets/track_spec.h"
#include "sim/track/track.h"

namespace redline {

struct TrackBuildOptions {
  /// Also build Track::visual_detail (the city's windows, ledges and roofs): a million triangles
  /// that only a renderer wants, so the headless commands leave it out.
  bool visual_detail = false;
};

/// The spec's road, validated: a bend tighter than half the road width, or two parts of the road
/// overlapping (the spline crossing itself), is an Error naming the spec's points.
Result<Track> buildTrack(const TrackSpec& spec, const TrackBuildOptions& options = {});

/// Height of the visual walls (m): lower than the collision walls, as the report did.
inline constexpr double kVisualWallHeightM = 1.1;

}  // namespace redline
