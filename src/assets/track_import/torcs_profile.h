#pragma once
// The elevation of each TORCS segment's two edges, resolved as TORCS resolves it (its track
// loader, track4.cpp's CreateSegRing, which version 3's track3.cpp shares): what a segment leaves
// out it inherits from the road so far.
//
//   - A segment starts at the heights its predecessor ended at (left and right edge apart), unless
//     it gives "z start" (both edges) or "z start left"/"z start right".
//   - It ends at "z end" if given; else at its start plus its length times "grade", where a grade
//     was ever given: the last grade given holds for every later segment that gives no end height;
//     else at the height its predecessor ended at (a level road stays level).
//   - Banking (left edge up): "banking start"/"banking end" if given, else the cross slope its
//     edges' heights make (a given "z start" or "z end" sets both edges, so a flat cross section).
//     Each edge is then its centre height ± tan(banking) · width / 2.
//   - Profile "spline" (the default) joins the start and end heights of each edge with a cubic
//     Hermite curve whose end slopes are "profil start/end tangent" (left/right), each inheriting
//     the previous segment's end slope; TORCS builds the road as "profil steps" flat pieces
//     (default: length / "profil steps length" + 1, the segment's or else the main track's, or 1),
//     the curve's heights at their ends. Profile "linear" is one straight ramp, whose slope becomes
//     the next segment's start slope.
// The first segment starts at height 0, level, with zero slopes.

#include <vector>

#include "assets/track_import/torcs_track_xml.h"

namespace redline {

/// One edge's height along a segment: Hermite from z0 to z1 with end slopes times the length.
struct TorcsEdgeProfile {
  double z0_m = 0;
  double z1_m = 0;
  double t0_m = 0;  ///< Start slope × the segment's length (TORCS's T1).
  double t1_m = 0;  ///< End slope × the segment's length (TORCS's T2).

  /// The curve at `t` in [0, 1] (TORCS's TrackSpline).
  [[nodiscard]] double at(double t) const;
};

struct TorcsSegmentProfile {
  TorcsEdgeProfile left, right;
  int steps = 1;              ///< Flat pieces the segment is built of (equal lengths).
  double width_m = 0;         ///< The road's width here (the main track's, or the segment's own).
  double nominal_length_m = 0;  ///< lg, or (radius + end radius) / 2 × arc: TORCS's `length`.

  /// Heights of the left and right edges at fraction `u` in [0, 1] of the segment's length: the
  /// curve at the steps' ends, straight between them, as TORCS's road surface is.
  [[nodiscard]] double leftAt(double u) const;
  [[nodiscard]] double rightAt(double u) const;
};

/// TORCS's length of a segment before a spiral's steps are fitted to its arc.
[[nodiscard]] double torcsNominalLength(const TorcsSegmentXml& segment);

/// One profile per segment, in order.
[[nodiscard]] std::vector<TorcsSegmentProfile> resolveTorcsProfiles(const TorcsTrackXml& track);

}  // namespace redline
