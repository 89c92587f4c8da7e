#pragma once
// A closed centripetal Catmull–Rom spline through control points, and even resampling by arc
// length. Centripetal (α = ½) parameterisation never forms cusps or self-loops within a segment,
// which matters for a track a user sketches with uneven point spacing (Yuksel et al., 2011).

#include <vector>

#include "core/vec3.h"

namespace redline {

/// Dense polyline along the closed spline, `per_segment` samples per control-point segment.
std::vector<Vec3> sampleClosedSpline(const std::vector<Vec3>& controls, int per_segment);

/// `count` points evenly spaced by arc length along the closed polyline, the first at its start.
std::vector<Vec3> resampleClosed(const std::vector<Vec3>& polyline, int count);

/// A value carried along the same closed spline (the road's width): `values[i]` at control i,
/// `per_segment` samples per segment, each lined up with sampleClosedSpline's sample of the same
/// index. Uniform Catmull–Rom in the segment's parameter, held within the four neighbours' range
/// so that a step in width does not overshoot into a bulge or a pinch.
std::vector<double> sampleClosedValues(const std::vector<double>& values, int per_segment);

/// The values of `polyline_values` (one per polyline point) at the `count` points
/// resampleClosed(polyline, count) gives, interpolated along each segment as the points are.
std::vector<double> resampleClosedValues(const std::vector<Vec3>& polyline,
                                         const std::vector<double>& polyline_values, int count);

/// Length of the closed polyline (m).
double closedLength(const std::vector<Vec3>& polyline);

}  // namespace redline
