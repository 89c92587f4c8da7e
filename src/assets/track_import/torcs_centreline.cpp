#include "assets/track_import/torcs_centreline.h"

#include <cmath>

namespace redline {
namespace {

/// `pose` moved `length` along a path of constant curvature k: a straight when k is 0, else the
/// arc of radius 1/k about the centre (x − sin θ / k, y + cos θ / k).
TorcsPose advance(const TorcsPose& pose, double k, double length) {
  TorcsPose out = pose;
  const double turn = k * length;
  if (std::fabs(turn) < 1e-12) {
    out.x_m += length * std::cos(pose.heading_rad);
    out.y_m += length * std::sin(pose.heading_rad);
  } else {
    out.heading_rad = pose.heading_rad + turn;
    out.x_m += (std::sin(out.heading_rad) - std::sin(pose.heading_rad)) / k;
    out.y_m += (std::cos(pose.heading_rad) - std::cos(out.heading_rad)) / k;
  }
  return out;
}

}  // namespace

double torcsLapLength(const std::vector<TorcsSegmentPlan>& plans) {
  double length = 0;
  for (const TorcsSegmentPlan& p : plans) length += p.length_m;
  return length;
}

TorcsPose torcsLapEnd(const std::vector<TorcsSegmentPlan>& plans, double offset) {
  TorcsPose pose;
  for (const TorcsSegmentPlan& p : plans) {
    const double step = p.length_m / static_cast<double>(p.step_curvature_per_m.size());
    for (const double k : p.step_curvature_per_m) pose = advance(pose, k + offset, step);
  }
  return pose;
}

std::vector<TorcsCentrelinePoint> sampleTorcsCentreline(const std::vector<TorcsSegmentPlan>& plans, int count,
                                                        double offset) {
  std::vector<TorcsCentrelinePoint> points;
  points.reserve(static_cast<std::size_t>(count));
  const double spacing = torcsLapLength(plans) / count;
  TorcsPose step_start;  // Pose at the start of the current step.
  double s_step = 0;     // Its distance from the start line.
  double s_segment = 0;  // The current segment's.
  std::size_t seg = 0, step = 0;
  for (int i = 0; i < count; ++i) {
    const double s = i * spacing;
    // Move on to the step holding s (a step ends where the next begins; s < the lap's length).
    for (;;) {
      const TorcsSegmentPlan& p = plans[seg];
      const double step_length = p.length_m / static_cast<double>(p.step_curvature_per_m.size());
      if (s < s_step + step_length || (seg + 1 == plans.size() && step + 1 == p.step_curvature_per_m.size())) break;
      step_start = advance(step_start, p.step_curvature_per_m[step] + offset, step_length);
      s_step += step_length;
      if (++step == p.step_curvature_per_m.size()) {
        step = 0;
        s_segment += p.length_m;
        ++seg;
      }
    }
    const TorcsSegmentPlan& p = plans[seg];
    const TorcsPose pose = advance(step_start, p.step_curvature_per_m[step] + offset, s - s_step);
    const double u = (s - s_segment) / p.length_m;
    const double left = p.profile.leftAt(u);
    const double right = p.profile.rightAt(u);
    const double w = p.profile.width_m;
    points.push_back({s, pose.x_m, pose.y_m, pose.heading_rad, (left + right) / 2, std::atan2(left - right, w), w});
  }
  return points;
}

}  // namespace redline
