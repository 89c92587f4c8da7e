#pragma once
// A read-only snapshot of one car after a tick: what the HUD, telemetry, the renderer, tests and
// scenarios read. Plain values only, no Bullet types.

#include <array>

#include "core/vec3.h"
#include "sim/vehicle/body_contact.h"

namespace redline {

struct WheelState {
  Vec3 visual_centre;           ///< Where to draw the wheel: contact + normal × visual radius (m).
  double visual_radius_m = 0;   ///< The tire's radius, also where the physics uses a smaller one.
  double steer_rad = 0;         ///< Road-wheel angle, positive to the right (rad).
  double spin_rad = 0;          ///< Accumulated rotation for drawing (rad).
  double suspension_length_m = 0;
  double load_N = 0;            ///< Vertical force on the tire (N).
  bool in_contact = false;
  bool sliding = false;         ///< The wheel's friction is in its sliding state.
  double omega_radps = 0;       ///< Spin (sim model; the classic model's wheels only roll).
  double slip_ratio = 0;        ///< κ = (ωr − v)/|v|, relaxed (sim model).
  double slip_angle_rad = 0;    ///< atan of the relaxed lateral slip, positive pushing right.
};

struct VehicleState {
  Vec3 position;                          ///< Centre of mass (m).
  std::array<double, 4> orientation{0, 0, 0, 1};  ///< Quaternion x, y, z, w.
  Vec3 velocity;                          ///< m/s, world.
  Vec3 angular_velocity;                  ///< rad/s, world.
  double up_z = 1;                        ///< Car's up axis · world up: 1 upright, < 0 upside down.
  double forward_speed_mps = 0;           ///< Along the car's forward axis (m/s).
  double lateral_speed_mps = 0;           ///< Along the car's right axis (m/s).
  double lateral_accel_g = 0;             ///< Filtered, positive to the right (g).
  double longitudinal_accel_g = 0;        ///< Filtered, positive forward (g).
  double yaw_rate_radps = 0;              ///< Positive turning right (rad/s).
  double body_slip_rad = 0;               ///< atan2(lateral, forward speed), positive right (rad).
  double engine_rpm = 0;
  int gear = 0;                           ///< -1 R, 0 N, 1..N.
  int target_gear = 0;                    ///< The gear being shifted to; = gear when not shifting.
  bool shifting = false;
  double drive_force_N = 0;               ///< Total tractive force asked of the tires (N).
  std::array<WheelState, 4> wheels{};     ///< FL, FR, RL, RR.
  int wheels_in_contact = 0;
  int nan_resets = 0;                     ///< Ticks at which a non-finite state was caught.
  bool abs_active = false;                ///< ABS released a wheel this tick (sim model).
  bool tc_active = false;                 ///< Traction control cut torque this tick (sim model).
  bool esc_active = false;                ///< Stability control braked a wheel this tick (sim model).
  bool clutch_locked = true;              ///< Sim model; the classic model has no clutch.
  /// The brake pedal the last tick was driven with, 0..1 (the stop lights; read by nothing in
  /// the physics).
  double brake_input = 0;
  /// Where the body touched something this tick (a wall scrape's sparks: body_contact.h); filled
  /// by the simulation from Bullet's manifolds after the step, read by nothing in the physics.
  BodyContact body_contact;
};

/// The car's forward axis in the world (unit vector).
Vec3 forwardAxis(const VehicleState& state);
/// Heading in the ground plane (rad): 0 along +y, positive turning right (towards +x).
double headingRad(const VehicleState& state);
/// Speed over the ground (m/s).
double groundSpeedMps(const VehicleState& state);

}  // namespace redline
