#include "app/io/car_sound.h"

#include <algorithm>
#include <cmath>

namespace redline {

SoundInputs soundInputs(const VehicleState& s, double throttle) {
  SoundInputs in;
  in.rpm = s.engine_rpm;
  in.load = std::clamp(throttle, 0.0, 1.0);
  for (const WheelState& w : s.wheels) {
    if (!w.in_contact) continue;  // A wheel in the air does not squeal.
    in.slip = std::max({in.slip, std::abs(w.slip_ratio), std::abs(std::tan(w.slip_angle_rad))});
  }
  in.speed_mps = std::hypot(s.velocity.x, s.velocity.y, s.velocity.z);
  return in;
}

SoundEvents SoundEventDetector::tick(const VehicleState& before, const VehicleState& after, bool in_contact) {
  SoundEvents e;
  if (primed_) {
    e.shift = after.gear != before.gear;
    if (in_contact && !was_in_contact_) {
      const double dv = std::hypot(after.velocity.x - before.velocity.x, after.velocity.y - before.velocity.y,
                                   after.velocity.z - before.velocity.z);
      e.impact = std::clamp(dv / kFullImpactMps, 0.0, 1.0);
    }
  }
  primed_ = true;
  was_in_contact_ = in_contact;
  return e;
}

}  // namespace redline
