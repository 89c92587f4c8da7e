#pragma once
// The plan view of each TORCS segment as TORCS builds it: a straight, or a turn made of its
// profile's steps, each an arc of constant radius.
//
// A turn of radius r (the centreline's), end radius r1 (default r) and arc a has TORCS's length
// (r + r1) / 2 · a. Its n steps (torcs_profile.h) are arcs of equal length; for a spiral
// (r1 ≠ r) their radii go linearly from r to r1, r_i = r + i (r1 − r) / (n − 1), and TORCS scales
// their common length so that together they turn through exactly a:
//     step length = a / Σ_i (1 / r_i).
// A spiral of one step is TORCS's too: one arc of radius r and length (r + r1) / 2 · a, which
// turns through a (r + r1) / 2r, not a. The track's author checked their lap closes with that.

#include <vector>

#include "assets/track_import/torcs_profile.h"
#include "assets/track_import/torcs_track_xml.h"

namespace redline {

struct TorcsSegmentPlan {
  double length_m = 0;                     ///< As built: the sum of its steps.
  std::vector<double> step_curvature_per_m;  ///< One per step, of equal lengths; > 0 turns left.
  TorcsSegmentProfile profile;
};

/// One plan per segment, in order; `profiles` from resolveTorcsProfiles(track).
[[nodiscard]] std::vector<TorcsSegmentPlan> planTorcsSegments(const TorcsTrackXml& track,
                                                              const std::vector<TorcsSegmentProfile>& profiles);

}  // namespace redline
