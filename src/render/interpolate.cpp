#include "render/interpolate.h"

#include <cmath>

namespace redline {

namespace {

Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
}

}  // namespace

VehicleState interpolate(const VehicleState& previous, const VehicleState& current, double alpha) {
  VehicleState s = current;
  s.position = lerp(previous.position, current.position, alpha);
  s.velocity = lerp(previous.velocity, current.velocity, alpha);
  // q and −q are the same rotation: take the one on the near side before blending.
  double d = 0;
  for (std::size_t i = 0; i < 4; ++i) d += previous.orientation[i] * current.orientation[i];
  const double sign = d < 0 ? -1.0 : 1.0;
  double norm = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    s.orientation[i] = previous.orientation[i] * sign * (1 - alpha) + current.orientation[i] * alpha;
    norm += s.orientation[i] * s.orientation[i];
  }
  norm = std::sqrt(norm);
  for (double& q : s.orientation) q /= norm;
  for (std::size_t w = 0; w < 4; ++w) {
    const WheelState& a = previous.wheels[w];
    const WheelState& b = current.wheels[w];
    s.wheels[w].visual_centre = lerp(a.visual_centre, b.visual_centre, alpha);
    s.wheels[w].steer_rad = a.steer_rad + (b.steer_rad - a.steer_rad) * alpha;
    s.wheels[w].spin_rad = a.spin_rad + (b.spin_rad - a.spin_rad) * alpha;
  }
  // The body's contact is the current tick's: it moves with the car drawn between the ticks.
  s.body_contact.point = {current.body_contact.point.x + s.position.x - current.position.x,
                          current.body_contact.point.y + s.position.y - current.position.y,
                          current.body_contact.point.z + s.position.z - current.position.z};
  s.engine_rpm = previous.engine_rpm + (current.engine_rpm - previous.engine_rpm) * alpha;
  s.forward_speed_mps = previous.forward_speed_mps + (current.forward_speed_mps - previous.forward_speed_mps) * alpha;
  return s;
}

}  // namespace redline
