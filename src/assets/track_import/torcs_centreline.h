#pragma once
// The centreline of a TORCS track's segments, integrated from the start line: its plan view
// exactly (each step a straight or an arc about its centre of curvature, in closed form), its
// height and banking from the edges' profiles (torcs_profile.h).
//
// TORCS's frame, kept: x east, y north, z up; the start line at the origin heading along +x; a
// left turn ("lft") turns anticlockwise. So are Redline's specs and a TUMFTM CSV (x_m, y_m).

#include <vector>

#include "assets/track_import/torcs_segments.h"

namespace redline {

struct TorcsPose {
  double x_m = 0;
  double y_m = 0;
  double heading_rad = 0;  ///< From +x, anticlockwise; not wrapped (a lap adds ±2π).
};

struct TorcsCentrelinePoint {
  double s_m = 0;  ///< Distance from the start line along the centreline.
  double x_m = 0;
  double y_m = 0;
  double heading_rad = 0;
  double z_m = 0;           ///< The centre's height: the mean of its edges'.
  double banking_rad = 0;   ///< atan((z_left − z_right) / width): left edge up.
  double width_m = 0;
};

/// The lap's length: the sum of the plans'.
[[nodiscard]] double torcsLapLength(const std::vector<TorcsSegmentPlan>& plans);

/// The pose at the end of the last segment, every step's curvature plus `curvature_offset_per_m`
/// (a uniform bend that turns a lap of length L by offset · L more: how closeTorcsLap removes a
/// heading error).
[[nodiscard]] TorcsPose torcsLapEnd(const std::vector<TorcsSegmentPlan>& plans, double curvature_offset_per_m);

/// `count` points evenly spaced along the lap, the first at the start line, the last one spacing
/// before the end (the lap closes on the first). Same curvature offset as torcsLapEnd.
[[nodiscard]] std::vector<TorcsCentrelinePoint> sampleTorcsCentreline(const std::vector<TorcsSegmentPlan>& plans,
                                                                      int count, double curvature_offset_per_m);

}  // namespace redline
