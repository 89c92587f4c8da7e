#include "sim/ai/path_steering.h"

#include <algorithm>
#include <cmath>

namespace redline {

float PathSteering::steer(const Centerline& c, const RacingLine& r, const CarSettings& car, const AiDriverSettings& s,
                          const VehicleState& state, const LinePosition& at, double speed_mps, double shift_m,
                          double join_m, double dt_s) {
  const double speed = speed_mps;
  const int ahead = at.index + pointsIn(at, s.preview_s * speed);
  const std::size_t k = static_cast<std::size_t>(c.wrap(ahead));
  const std::size_t k_next = static_cast<std::size_t>(c.wrap(ahead + 1));
  const double kappa = r.curvature[k];
  const double line_heading = std::atan2(r.points[k_next].x - r.points[k].x, r.points[k_next].y - r.points[k].y);
  double heading_error = line_heading - headingRad(state);
  heading_error = std::atan2(std::sin(heading_error), std::cos(heading_error));
  // The cross-track error where the car is, against its line there (the heading error is the
  // preview's). Measured across the road at the point ahead instead, a car d behind it in a bend
  // of the road's curvature κ read ~κ·d²/2 and the line's offset there, not here: on the minimum-
  // curvature line, which runs from one edge to the other through a bend, that put the car
  // wide of its line on the exits (Greeble City 62 wall hits in 3 laps, 22 measured here).
  const double limit_here = c[at.index].half_width_m - std::min(s.pass_edge_room_m, r.margin_m);  // As traffic_rules.cpp.
  const double error_left = at.lateral_m - std::clamp(r.offset_m[at.here] + shift_m + join_m, -limit_here, limit_here);
  integral_ = std::clamp(integral_ + error_left * dt_s, -s.integral_limit_m_s, s.integral_limit_m_s);
  const double feed_forward =
      car.chassis.wheelbase_m * kappa + s.understeer_rad_per_g * speed * speed * kappa / 9.80665;
  const double line_yaw_rate = -speed * kappa;  // Right-positive, as the state's yaw rate.
  const double delta = -feed_forward + heading_error +
                       std::atan(s.cross_track_gain * error_left / (speed + s.cross_track_soft_mps)) +
                       s.yaw_damping_s * (line_yaw_rate - state.yaw_rate_radps) + s.integral_gain * integral_;
  const double usable = car.chassis.wheelbase_m * s.steer_grip_g * 9.80665 / std::max(1.0, speed * speed) +
                        s.understeer_rad_per_g + s.steer_allowance_rad;
  return static_cast<float>(std::clamp(std::clamp(delta, -usable, usable) / car.steering.max_angle_rad, -1.0, 1.0));
}

}  // namespace redline
