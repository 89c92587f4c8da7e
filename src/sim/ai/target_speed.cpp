#include "sim/ai/target_speed.h"

#include <algorithm>
#include <cmath>

namespace redline {

double targetSpeedMps(const Centerline& c, const RacingLine& r, const AiDriverSettings& s, const LinePosition& at,
                      double speed_mps, double shift_m, double speed_cap_mps) {
  const int anticipate = pointsIn(at, s.anticipation_s * speed_mps) + 1;
  double target = 1e9;
  for (int i = 0; i <= anticipate; ++i) {
    target = std::min(target, r.speed_mps[static_cast<std::size_t>(c.wrap(at.index + i))]);
  }
  return std::min(target * (1.0 - s.off_line_slowdown_per_m * std::fabs(shift_m)), speed_cap_mps);
}

double plannedDecelMps2(const Centerline& c, const RacingLine& r, const AiDriverSettings& s, const LinePosition& at,
                        double speed_mps) {
  const int j = at.index + pointsIn(at, s.anticipation_s * speed_mps);
  const auto k = static_cast<std::size_t>(c.wrap(j)), k_next = static_cast<std::size_t>(c.wrap(j + 1));
  const double v = r.speed_mps[k], v_next = r.speed_mps[k_next];
  return std::max(0.0, (v * v - v_next * v_next) / (2 * std::max(1e-3, r.step_m[k])));
}

}  // namespace redline
