#pragma once
// A TUMFTM file's rows as the road's control points.
//
// 1. The middle of the road. The database's reference line is not the middle where the two
//    widths differ: each point moves (w_left − w_right)/2 along its left normal, and the road there
//    is w_left + w_right wide.
// 2. Even spacing. The rows are about 5 m apart but unevenly; the centripetal spline through them
//    (sim/track/spline.h) is resampled to points kTumftmSpacingM apart, widths carried along.
// 3. Smoothing. The centrelines come from GPS points and the widths from satellite images: a few
//    centimetres of noise at 5 m spacing is a curvature noise of ~0.003 /m (measured on the three
//    shared circuits: a 330 m radius wobbling on every straight) which an AI steering by curvature
//    would feel as spikes. Taubin's λ|μ filter (Taubin 1995, "A signal processing approach to fair
//    surface design") is a low-pass that does not shrink as plain averaging does: each pass is a
//    Laplacian step by λ and one back by μ, so a wave of k = 1 − cos(2π·spacing/wavelength) keeps
//        ((1 − λk)(1 − μk))^passes
//    of itself. With μ = −λ that is (1 − λ²k²)^passes: never more than 1 (no wave grows; Taubin's
//    μ < −λ makes long waves grow a little: a 100 m circle 3 cm wider) and the shrinking only of
//    second order. λ = 0.5, 20 passes, 5 m: a 20 m wave keeps 0.3 %, a 40 m one 65 %, a 60 m one
//    91 %, a lap's own shape (wavelengths of hundreds of metres) all but all (a circle of 100 m
//    radius loses under a millimetre).
// 4. Crossings. A file without z_m whose centreline crosses itself (Suzuka's) has its later pass
//    raised on a bridge at each crossing (crossing_raise.h), at build time: the spec names the
//    file, and the z is the road's wherever it is built from it.

#include "assets/road_controls.h"
#include "assets/tumftm_csv.h"

namespace redline {

/// Spacing of the control points made from a TUMFTM file (m): the database's own.
inline constexpr double kTumftmSpacingM = 5.0;

struct TumftmSmoothing {
  double lambda = 0.5;
  double mu = -0.5;
  int passes = 20;  ///< 0: no smoothing.
};

RoadControls tumftmRoad(const TumftmCsv& csv, const TumftmSmoothing& smoothing = {});

/// The rows' reference points moved to the middle of the road (step 1 alone), in order, and the
/// road's full width at each (m): for tests and for the import's report.
void tumftmMiddle(const std::vector<TumftmCsvRow>& rows, std::vector<Vec3>& middle, std::vector<double>& widths_m);

}  // namespace redline
