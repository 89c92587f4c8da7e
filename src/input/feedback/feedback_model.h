#pragma once
// The device-independent force-feedback signal, from what the sim reports of a car each tick.
// No SDL: backends (feedback_output.h) map it to a device.
//
// Sign conventions (docs/design.md): a steering force is positive pushing the wheel (or the
// Falcon's X) to the right; a throttle force positive pushing the pedal (Falcon's Z) towards
// more throttle. The report (section 2): steering right while the car pulls G's to the left
// gives a force to the left. The car's lateral acceleration in a right-hand turn is to the
// right (lateral_accel_g > 0) and the driver is thrown left, so
//   lateral term  = -lateral_strength * lat_g / full_scale_g            (follows -lat_g)
//   throttle term = -throttle_strength * long_g / full_scale_g         (resists accelerating)
// The front tires' aligning torque turns the wheels back towards straight (their slip angle
// α > 0 pushes right, so the torque is to the left), rising with α to its peak and fading
// as the tire slides, which a driver feels as the wheel going light:
//   aligning term = -aligning_strength * mean_front (Fz/Fz0) * x * exp((1 - x²)/2),  x = α/α_peak
// Contact onset gives a jolt along the velocity change of that tick (car frame), decaying
// with jolt_decay_s; the front suspension's high-frequency motion gives a periodic rumble at
// speed / rumble_wavelength_m (the sim has no kerb flag, so a kerb is felt as what it does to
// the suspension).

#include "input/feedback/feedback_settings.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

struct FeedbackForces {
  double steer = 0;      ///< -1..1, positive to the right.
  double throttle = 0;   ///< -1..1, positive towards more throttle.
  double rumble = 0;     ///< 0..1: strength for a pad's rumble motors (collision + roughness).
  // The terms before gain and clamping, for the log and tests.
  double lateral = 0, aligning = 0, collision_steer = 0, collision_throttle = 0, road = 0;
};

class FeedbackModel {
 public:
  explicit FeedbackModel(FeedbackSettings settings = {}) : s_(settings) {}

  /// One tick: the car's state after it and whether the chassis touches a wall or a car.
  const FeedbackForces& update(const VehicleState& state, bool in_contact, double dt_s);
  [[nodiscard]] const FeedbackForces& forces() const { return out_; }
  void setSettings(const FeedbackSettings& settings) { s_ = settings; }

 private:
  double aligningTerm(const VehicleState& state) const;
  double roadRoughness(const VehicleState& state, double dt_s);

  FeedbackSettings s_;
  FeedbackForces out_;
  bool primed_ = false;         ///< Has seen one tick (the differences need two).
  bool was_in_contact_ = false;
  double prev_forward_mps_ = 0, prev_lateral_mps_ = 0;
  double jolt_steer_ = 0, jolt_throttle_ = 0;   ///< The decaying jolt (-1..1).
  double prev_susp_m_[2] = {0, 0};              ///< Front suspension lengths (m).
  double susp_speed_lp_[2] = {0, 0};            ///< Low-passed suspension speed (m/s).
  double roughness_ = 0;                        ///< Low-passed |high-passed speed| (m/s).
  double rumble_phase_ = 0;                     ///< Cycles (wrapped to 0..1).
};

}  // namespace redline
