#pragma once
// The path a lap-time simulation drives: evenly or unevenly spaced points along a line, with the
// line's curvature and the road's slope at each. Nothing else about the track matters to a
// quasi-steady-state lap: the car is a point that follows the path exactly.

#include <vector>

#include "core/error.h"
#include "sim/ai/racing_line.h"
#include "sim/track/centerline.h"

namespace redline {

struct LapPath {
  std::vector<double> curvature;           ///< Signed horizontal curvature, positive left (1/m).
  std::vector<double> step_m;              ///< Distance from point i to point i+1 (m); closed: the
                                           ///< last is back to point 0.
  /// Cross slope, positive with the left edge higher (rad); empty: flat.
  std::vector<double> banking_rad;
  /// Rise per metre from point i to i+1 (-); empty: level.
  std::vector<double> grade;
  /// d²z/ds² at point i (1/m): positive in a dip, where the road presses the car down; empty: none.
  std::vector<double> vertical_curvature;
  /// A lap (the end joins the start) or an open road (a straight run from `start_speed_mps`).
  bool closed = true;
  double start_speed_mps = 0;  ///< Open road only: the speed at point 0 (m/s).

  [[nodiscard]] int size() const { return static_cast<int>(curvature.size()); }
  /// Σ step_m over the points the car drives: all of them on a lap, all but the last open (m).
  [[nodiscard]] double length() const;
};

/// The path's shape is usable: at least 3 points, every array the same length (or the optional
/// ones empty), steps > 0 and finite, curvature finite. An Error names the first bad field.
Result<bool> checkLapPath(const LapPath& path);

/// The road's centre, with its banking and the slopes of its elevation.
LapPath lapPathFromCenterline(const Centerline& line);

/// The racing line (index for index on `line`'s points), with the centre's banking at each point
/// and the slopes of the line's own elevation.
LapPath lapPathFromRacingLine(const RacingLine& racing, const Centerline& line);

}  // namespace redline
