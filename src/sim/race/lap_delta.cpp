#include "sim/race/lap_delta.h"

#include <algorithm>

namespace redline {

LapDelta::LapDelta(const std::vector<DistanceTime>& samples) {
  for (const DistanceTime& s : samples) {
    if (samples_.empty() || s.distance_m > samples_.back().distance_m) {
      samples_.push_back(s);
    } else {
      samples_.back().time_s = s.time_s;
    }
  }
}

std::optional<double> LapDelta::timeAtS(double distance_m) const {
  if (!valid() || !(distance_m >= samples_.front().distance_m) || distance_m > samples_.back().distance_m) {
    return std::nullopt;
  }
  // The first sample at or past d; the one before it is below d (distances strictly increase).
  const auto hi = std::lower_bound(samples_.begin(), samples_.end(), distance_m,
                                   [](const DistanceTime& s, double d) { return s.distance_m < d; });
  if (hi == samples_.begin()) return hi->time_s;
  const DistanceTime& b = *hi;
  const DistanceTime& a = *(hi - 1);
  // t(d) = t_a + (d − d_a)/(d_b − d_a) · (t_b − t_a); d_b > d_a by construction.
  const double f = (distance_m - a.distance_m) / (b.distance_m - a.distance_m);
  return a.time_s + f * (b.time_s - a.time_s);
}

std::optional<double> LapDelta::deltaS(double distance_m, double time_s) const {
  const std::optional<double> best = timeAtS(distance_m);
  if (!best) return std::nullopt;
  return time_s - *best;
}

}  // namespace redline
