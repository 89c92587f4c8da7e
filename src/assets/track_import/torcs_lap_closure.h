#pragma once
// Does a TORCS track's lap close, and closing it. TORCS builds the road segment by segment from
// the start line and never joins the last segment's end to the first's start: a track closes as
// well as its author made it (the shipped ones within centimetres). Here the miss is measured,
// a small one is spread over the lap, and a large one refused.
//
// Spreading it, in two steps, neither of which bends one place more than another:
//   1. heading: the end's heading misses a whole number of turns by δθ; every step's curvature is
//      offset by −δθ / L (L the lap's length), which turns the lap by exactly −δθ more. On a
//      3.6 km lap a 0.1° miss is a curvature of 5·10⁻⁷ /m, a radius of 2000 km.
//   2. position, height, banking: what still misses at the end, (dx, dy), dz and the banking's
//      difference, is taken off each point in proportion to its distance from the start line,
//      p(s) −= miss · s / L: a shear spread evenly over the lap.
// Refused: a miss over the limits, or one whose heading, once closed by step 1, leaves the end
// farther than the distance limit from the start (the bend moves the end by about the heading
// miss times the lap's radius).

#include <vector>

#include "assets/track_import/torcs_centreline.h"
#include "core/error.h"

namespace redline {

/// How far a lap may miss and still be closed (bigger is refused: the file is not a closed road).
struct TorcsClosureLimits {
  double max_gap_m = 5.0;              ///< Plan distance (before and after the bend), and height, end to start.
  double max_heading_error_deg = 5.0;  ///< After whole turns are taken off.
};

/// How the lap as TORCS builds it misses its start.
struct TorcsClosure {
  double gap_x_m = 0;  ///< End minus start.
  double gap_y_m = 0;
  double gap_m = 0;    ///< Plan distance.
  double heading_error_rad = 0;  ///< End heading minus start heading minus the whole turns.
  int turns = 0;                 ///< Whole turns: +1 anticlockwise, −1 clockwise, 0 figure of eight.
  double z_gap_m = 0;            ///< Centre height at the end minus at the start.
  double banking_gap_rad = 0;
};

[[nodiscard]] TorcsClosure measureTorcsClosure(const std::vector<TorcsSegmentPlan>& plans);

/// `count` evenly spaced points of the closed lap, or an Error naming `file`, line and `key`
/// (the segment list) when the miss is over `limits`.
[[nodiscard]] Result<std::vector<TorcsCentrelinePoint>> closeTorcsLap(const std::vector<TorcsSegmentPlan>& plans,
                                                                      int count, const TorcsClosureLimits& limits,
                                                                      const std::string& file, int line,
                                                                      const std::string& key);

}  // namespace redline
