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
  // Never more pedal than the tires' grip can use, and, cornering, beyond the plan's own braking
  // (which its speed profile already fits inside the friction circle) only the share of the grip
  // the circle leaves beside the cornering, as for the throttle: a car braking hard for the car
  // ahead at 0.6 g in a bend (a 12-car race on Greeble City) ran 2 m wide into the wall.
  const double grip_brake = std::min(1.0, d.grip_decel_mps2 / d.full_brake_mps2);
  const double circle_brake = s.feed_forward_pedals ? grip_brake * d.drive_share : grip_brake;
  const double plan_brake = std::max(0.0, feed_forward) / d.full_brake_mps2;
  const double most_brake = std::min(grip_brake, std::max(plan_brake, circle_brake));
  if (feed_forward > 0) {
    // In the plan's braking zone: brake as it plans, more if over its speed and less if under,
    // down to none brake_gain·error under it. Only well under the plan (the feed-forward used
    // up) does the throttle come in: braking only while over the target switched the pedals
    // between the plan's brake and the cruise throttle every few ticks whenever the car was
    // near its target in a braking zone (Hill Circuit's fast sweep at 250 km/h, 0.34 brake and
    // 0.4 throttle in turn), each switch a pitch and a load transfer that the tires, at the
    // limit in the bend, felt as a weave (0.8-1.34 g lateral).
    const double brake = feed_forward / d.full_brake_mps2 - s.brake_gain_per_mps * error;
    if (brake > 0) {
      in.brake = static_cast<float>(std::min(brake, most_brake));
      return;
    }
  }
  if (error >= 0) {
    in.throttle = static_cast<float>(std::clamp(s.cruise_throttle + s.throttle_gain_per_mps * error, 0.0, most));
  } else if (error > -s.lift_band_mps) {
    in.throttle = static_cast<float>(std::clamp(s.cruise_throttle + s.lift_gain_per_mps * error, 0.0, most));
  } else {
    in.brake = static_cast<float>(
        std::clamp(-s.brake_gain_per_mps * (error + s.lift_band_mps), 0.0, s.feed_forward_pedals ? most_brake : 1.0));
  }
}

}  // namespace redline
