#include "assets/track_import/torcs_segments.h"

namespace redline {

std::vector<TorcsSegmentPlan> planTorcsSegments(const TorcsTrackXml& track,
                                                const std::vector<TorcsSegmentProfile>& profiles) {
  std::vector<TorcsSegmentPlan> plans;
  plans.reserve(track.segments.size());
  for (std::size_t k = 0; k < track.segments.size(); ++k) {
    const TorcsSegmentXml& s = track.segments[k];
    TorcsSegmentPlan plan;
    plan.profile = profiles[k];
    const int n = plan.profile.steps;
    const double length = plan.profile.nominal_length_m;
    if (s.type == TorcsSegmentType::Straight) {
      plan.length_m = length;
      plan.step_curvature_per_m.assign(n, 0.0);
      plans.push_back(std::move(plan));
      continue;
    }
    const double side = s.type == TorcsSegmentType::Left ? 1.0 : -1.0;
    const double r0 = s.radius_m->si;
    const double r1 = s.end_radius_m ? s.end_radius_m->si : r0;
    const double arc = s.arc_rad->si;
    double step_length = length / n;
    double dr = 0;
    if (r1 != r0 && n > 1) {
      dr = (r1 - r0) / (n - 1);
      double turned = 0;
      for (int i = 0; i < n; ++i) turned += step_length / (r0 + i * dr);
      step_length *= arc / turned;
    }
    for (int i = 0; i < n; ++i) plan.step_curvature_per_m.push_back(side / (r0 + i * dr));
    plan.length_m = step_length * n;
    plans.push_back(std::move(plan));
  }
  return plans;
}

}  // namespace redline
