#include "assets/track_import/torcs_lap_closure.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace redline {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kDeg = std::numbers::pi / 180;

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

TorcsClosure measureTorcsClosure(const std::vector<TorcsSegmentPlan>& plans) {
  TorcsClosure c;
  const TorcsPose end = torcsLapEnd(plans, 0.0);
  c.gap_x_m = end.x_m;  // The lap starts at the origin.
  c.gap_y_m = end.y_m;
  c.gap_m = std::hypot(end.x_m, end.y_m);
  c.turns = static_cast<int>(std::lround(end.heading_rad / kTwoPi));
  c.heading_error_rad = end.heading_rad - kTwoPi * c.turns;
  const TorcsSegmentProfile& first = plans.front().profile;
  const TorcsSegmentProfile& last = plans.back().profile;
  c.z_gap_m = (last.leftAt(1) + last.rightAt(1)) / 2 - (first.leftAt(0) + first.rightAt(0)) / 2;
  c.banking_gap_rad = std::atan2(last.leftAt(1) - last.rightAt(1), last.width_m) -
                      std::atan2(first.leftAt(0) - first.rightAt(0), first.width_m);
  return c;
}

Result<std::vector<TorcsCentrelinePoint>> closeTorcsLap(const std::vector<TorcsSegmentPlan>& plans, int count,
                                                        const TorcsClosureLimits& limits, const std::string& file,
                                                        int line, const std::string& key) {
  const TorcsClosure c = measureTorcsClosure(plans);
  const double length = torcsLapLength(plans);
  const double offset = -c.heading_error_rad / length;
  const TorcsPose end = torcsLapEnd(plans, offset);
  // Bending the lap to close its heading moves its end (by about the heading miss times the
  // lap's radius): what is left to shear off must be small too.
  const double residual_m = std::hypot(end.x_m, end.y_m);
  if (c.gap_m > limits.max_gap_m || std::fabs(c.z_gap_m) > limits.max_gap_m ||
      std::fabs(c.heading_error_rad) > limits.max_heading_error_deg * kDeg || residual_m > limits.max_gap_m) {
    std::string got = "an end " + fixed(c.gap_m, 2) + " m from the start, " + fixed(c.z_gap_m, 2) +
                      " m above it, heading " + fixed(c.heading_error_rad / kDeg, 2) + " deg off";
    if (residual_m > limits.max_gap_m) got += " (" + fixed(residual_m, 2) + " m once its heading is closed)";
    return Error{file, line, key,
                 "segments that close the lap (the last one ending within " + fixed(limits.max_gap_m, 0) + " m and " +
                     fixed(limits.max_heading_error_deg, 0) + " deg of the first one's start)",
                 got};
  }
  std::vector<TorcsCentrelinePoint> points = sampleTorcsCentreline(plans, count, offset);
  for (TorcsCentrelinePoint& p : points) {
    const double f = p.s_m / length;
    p.x_m -= end.x_m * f;
    p.y_m -= end.y_m * f;
    p.z_m -= c.z_gap_m * f;
    p.banking_rad -= c.banking_gap_rad * f;
  }
  return points;
}

}  // namespace redline
