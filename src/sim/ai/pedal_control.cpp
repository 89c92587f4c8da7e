#include "sim/ai/pedal_control.h"

#include <algorithm>
#include <cmath>

namespace redline {

double driveShare(double lateral_accel_mps2, double lateral_limit_mps2) {
  if (lateral_limit_mps2 <= 0) return 0;
  const double ratio = std::min(1.0, std::fabs(lateral_accel_mps2) / lateral_limit_mps2);
  return std::sqrt(1.0 - ratio * ratio);
}

void setPedals(const PedalDemand& d, const AiDriverSettings& s, DriverInput& in) {
  const double error = d.error_mps;
  const double most = s.feed_forward_pedals ? s.cruise_throttle + (1.0 - s.cruise_throttle) * d.drive_share : 1.0;
  const double feed_forward = s.feed_forward_pedals ? d.planned_decel_mps2 - d.drag_decel_mps2 : 0.0;
  if (feed_forward > 0 && error < 0) {
    // In the plan's braking zone and not under its speed: brake as it plans, and more if over.
    const double most_brake = std::min(1.0, d.grip_decel_mps2 / d.full_brake_mps2);
    in.brake = static_cast<float>(
        std::clamp(feed_forward / d.full_brake_mps2 - s.brake_gain_per_mps * error, 0.0, most_brake));
    return;
  }
  if (error >= 0) {
    in.throttle = static_cast<float>(std::clamp(s.cruise_throttle + s.throttle_gain_per_mps * error, 0.0, most));
  } else if (error > -s.lift_band_mps) {
    in.throttle = static_cast<float>(std::clamp(s.cruise_throttle + s.lift_gain_per_mps * error, 0.0, most));
  } else {
    in.brake = static_cast<float>(std::clamp(-s.brake_gain_per_mps * (error + s.lift_band_mps), 0.0, 1.0));
  }
}

}  // namespace redline
