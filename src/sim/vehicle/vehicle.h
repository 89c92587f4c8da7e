#pragma once
// The interface every vehicle model implements. The simulation calls beforeStep (controls and
// forces for this tick), steps the world, then afterStep (measurements). Models own their state;
// settings arrive as a whole CarSettings, applied at a tick boundary.

#include "core/state_hash.h"
#include "sim/driver_input.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/pose.h"
#include "sim/vehicle/vehicle_state.h"

class btRigidBody;

namespace redline {

class Vehicle {
 public:
  virtual ~Vehicle() = default;

  virtual void beforeStep(const DriverInput& input, double dt_s) = 0;
  virtual void afterStep(double dt_s) = 0;

  [[nodiscard]] virtual const VehicleState& state() const = 0;
  virtual void hash(StateHash& h) const = 0;

  [[nodiscard]] virtual const CarSettings& settings() const = 0;
  /// Takes effect from the next beforeStep. Geometry changes (rest length) included.
  virtual void setSettings(const CarSettings& settings) = 0;

  /// Puts the car at `pose`, at rest, upright (the tuning panel's reset button; NaN recovery).
  virtual void resetTo(const Pose& pose) = 0;

  /// Sets the car moving straight ahead at `speed_mps`, wheels and engine turning to match
  /// (test set-ups that need a speed the car cannot reach by itself).
  virtual void setForwardSpeed(double speed_mps) = 0;

  /// The chassis as Bullet sees it (contacts with walls and other cars).
  [[nodiscard]] virtual const btRigidBody& chassisBody() const = 0;

  /// Keeps this tick's body contact report in state() (the simulation's, after afterStep; what
  /// is drawn only: the physics never reads it).
  virtual void setBodyContact(const BodyContact& contact) = 0;
};

}  // namespace redline
