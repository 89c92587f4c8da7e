#pragma once
// A car's whole state between two ticks, saved and restored (docs/design.md, "LAN races": the
// window client's prediction puts its car back to the server's state at an older tick and
// re-simulates its own inputs from there). Restoring a snapshot and stepping gives the state
// hash the car would have had had it never been saved: everything a tick reads from the last
// one is here, bit for bit.
//
// The body is kept as Bullet keeps it (the basis as a matrix, not a quaternion: a round trip
// through a quaternion is not exact). The sim model's internals are the model's own objects,
// copied: they are values with no pointers into the world.

#include <array>
#include <optional>

#include "core/vec3.h"
#include "sim/assists/abs.h"
#include "sim/assists/stability_control.h"
#include "sim/assists/traction_control.h"
#include "sim/driveline/auto_clutch.h"
#include "sim/driveline/driveline.h"
#include "sim/gearbox/gearbox.h"
#include "sim/tire/tire_slip.h"
#include "sim/vehicle/body_motion.h"
#include "sim/vehicle/vehicle_state.h"
#include "sim/world/surface.h"

class btRigidBody;

namespace redline {

class Vehicle;

/// The chassis as a rigid body: pose, velocities, and what Bullet carries from one step to the
/// next for it (the interpolation transform and velocities used by continuous collision, the
/// sleeping state). Forces are not: Bullet clears them at the end of every step.
struct CarBodySnapshot {
  Vec3 position;                      ///< Centre of mass (m).
  std::array<double, 9> basis{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< Rotation, row major.
  Vec3 velocity_mps;
  Vec3 angular_velocity_radps;        ///< World frame.
  Vec3 interpolation_position;        ///< (m)
  std::array<double, 9> interpolation_basis{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 interpolation_velocity_mps;
  Vec3 interpolation_angular_velocity_radps;
  int activation_state = 1;           ///< Bullet's ACTIVE_TAG etc.
  double deactivation_time_s = 0;
};

/// The body of `body` now / put back into it (velocities, pose and Bullet's step memory).
CarBodySnapshot saveBody(const btRigidBody& body);
void restoreBody(btRigidBody& body, const CarBodySnapshot& snapshot);

/// A body placed at a pose given as a quaternion (x, y, z, w) with its velocities, the rest
/// as a body at rest there would have it: what a network snapshot gives of a car.
CarBodySnapshot bodyAt(const Vec3& position, const std::array<double, 4>& orientation, const Vec3& velocity_mps,
                       const Vec3& angular_velocity_radps);

/// One wheel's suspension contact as the sim model keeps it from tick to tick.
struct SimWheelContact {
  bool hit = false;
  Vec3 point;
  Vec3 normal;
  double compression_m = 0;
  double compression_rate_mps = 0;
  double load_N = 0;
  Vec3 forward;   ///< Wheel heading in the ground plane.
  Vec3 right;
  double vx = 0;  ///< Contact-point velocity along forward / right (m/s).
  double vy = 0;
  Surface surface = Surface::Asphalt;  ///< Under the wheel (sim/world/surface.h).
};

/// The sim model's internals between ticks: wheels (spin, slip, suspension contact), driveline,
/// gearbox, clutch, assists, the filtered accelerations.
struct SimCarInternals {
  Driveline driveline;
  Gearbox gearbox;
  AutoClutch clutch;
  AntiLockBrakes abs;
  TractionControl tc;
  StabilityControl esc;
  std::array<WheelSpin, 4> spin{};
  std::array<TireSlip, 4> slip{};
  std::array<SimWheelContact, 4> contact{};
  std::array<double, 4> spin_angle{};
  std::array<double, 4> steer{};
  std::array<double, 4> sliding{};
  AccelerationMeter accel;
  double drive_force_N = 0;
  int nan_resets = 0;
  VehicleState state;  ///< What the last tick measured (the HUD's, the AI's view).
};

struct CarStateSnapshot {
  CarBodySnapshot body;
  /// The sim model's; empty for a model that cannot be restored (the classic one).
  std::optional<SimCarInternals> sim;
};

/// Car `car`'s whole state between ticks; empty for a model that cannot be saved (the classic
/// model: Bullet's raycast vehicle keeps state of its own).
std::optional<CarStateSnapshot> saveCarState(const Vehicle& car);
/// Puts `car` back to a saved state; false (nothing changed) where its model cannot, or the
/// snapshot is not the sim model's. The car's settings must be those it was saved with.
bool restoreCarState(Vehicle& car, const CarStateSnapshot& snapshot);

}  // namespace redline
