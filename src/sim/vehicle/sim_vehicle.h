#pragma once
// The sim vehicle model: wheels driven by torque, with real tire slip (the report's biggest
// limitation, section 4.2.1, removed). A Bullet rigid body carries the chassis; everything else is
// ours, integrated once per tick with the wheels and driveline substepped inside it:
//
//   contact     a ray per wheel from its suspension mount along the car's down axis
//   suspension  spring, two-rate damper, bump stop, anti-roll bar per axle (suspension.h)
//   tires       relaxation-length slips (tire_slip.h) into a combined-slip brush tire
//               (brush_tire.h), plus damping of the contact patch at walking pace so the tire's
//               low-speed spring does not ring
//   driveline   engine with inertia, auto clutch, gearbox (the report's rules or manual),
//               centre coupling and limited-slip differentials (driveline.h)
//   brakes      front/rear bias and handbrake, as friction on the wheel; ABS and traction
//               control modulate the pedals (assists/)
//   aero        drag at the centre of mass, downforce split between the axles: it loads the
//               tires, so it adds grip
//
// Forces from the substeps are averaged and applied to the chassis at each contact point.

#include <array>

#include "sim/assists/abs.h"
#include "sim/assists/stability_control.h"
#include "sim/assists/traction_control.h"
#include "sim/driveline/auto_clutch.h"
#include "sim/driveline/driveline.h"
#include "sim/gearbox/gearbox.h"
#include "sim/tire/tire_slip.h"
#include "sim/vehicle/body_motion.h"
#include "sim/vehicle/car_state_snapshot.h"
#include "sim/vehicle/chassis_body.h"
#include "sim/world/surface.h"
#include "sim/vehicle/vehicle.h"
#include "sim/world/nearby_triangles.h"

namespace redline {

class PhysicsWorld;

/// Where each wheel's suspension is mounted, from the car's design geometry.
struct SimWheelPlacement {
  Vec3 mount;              ///< Relative to the centre of mass (m).
  double radius_m = 0;     ///< Tire rolling radius (m).
  double static_load_N = 0;
  bool front = false;
};

std::array<SimWheelPlacement, 4> computeSimPlacements(const CarSettings& car);

class SimVehicle final : public Vehicle {
 public:
  SimVehicle(PhysicsWorld& world, const CarSettings& settings, const Pose& pose);

  void beforeStep(const DriverInput& input, double dt_s) override;
  void afterStep(double dt_s) override;
  [[nodiscard]] const VehicleState& state() const override { return state_; }
  void setBodyContact(const BodyContact& contact) override { state_.body_contact = contact; }
  void hash(StateHash& h) const override;
  [[nodiscard]] const CarSettings& settings() const override { return settings_; }
  void setSettings(const CarSettings& settings) override;
  void resetTo(const Pose& pose) override;
  void setForwardSpeed(double speed_mps) override;
  /// The car's whole state between ticks (car_state_snapshot.h).
  [[nodiscard]] CarStateSnapshot saveState() const;
  /// Puts back a state saved from a car of the same settings; false for a snapshot with no
  /// sim model's internals.
  bool restoreState(const CarStateSnapshot& snapshot);
  [[nodiscard]] const btRigidBody& chassisBody() const override { return body_.body(); }

  [[nodiscard]] const Driveline& driveline() const { return driveline_; }
  [[nodiscard]] const Gearbox& gearbox() const { return gearbox_; }
  [[nodiscard]] btRigidBody& body() { return body_.body(); }

 private:
  using Contact = SimWheelContact;

  void castWheels();
  void computeLoads();
  /// `forward_speed_mps`: the body's velocity along its forward axis, as beforeStep read it.
  void integrateWheels(const DriverInput& in, bool hold_brake, double forward_speed_mps, double dt_s);
  void applyAero();
  void refreshState();

  CarSettings settings_;
  std::array<SimWheelPlacement, 4> placement_;
  ChassisBody body_;
  Driveline driveline_;
  Gearbox gearbox_;
  AutoClutch clutch_;
  AntiLockBrakes abs_;
  TractionControl tc_;
  StabilityControl esc_;
  std::array<WheelSpin, 4> spin_{};
  std::array<TireSlip, 4> slip_{};
  std::array<Contact, 4> contact_{};
  std::array<double, 4> spin_angle_{};
  std::array<double, 4> steer_{};
  std::array<double, 4> sliding_{};
  AccelerationMeter accel_;
  Pose spawn_;
  double drive_force_N_ = 0;
  int nan_resets_ = 0;
  VehicleState state_;
  /// The track's triangles around the wheels, for their rays (a cache: it changes no result).
  NearbyTriangles nearby_;
};

}  // namespace redline
