#pragma once
// The classic vehicle model: the 2008 report's Audi R8 on Bullet's btRaycastVehicle (report
// sections 4.1–4.4 and 8.5). The chassis is pushed by forces at the wheel contacts; wheels have
// no spin of their own, so they cannot spin up or lock (the report's limitation 4.2.1).
//
// Per tick:
//   gearbox  report rules (gearbox.h), reverse rules (reverse_rule.h)
//   engine   rpm from road speed, torque from equation 1 (classic_engine.h)
//   drive    F = T · gear · final drive · efficiency / r per axle, split front/rear by the
//            drivetrain. The report wrote F = T / r (eq. 2) because its torque already stood for
//            wheel torque; carried through the gearbox it is the same law with the gearing the
//            report's own Table 1 gives. Each wheel's force is capped at μ · load, since a
//            wheel that cannot spin must not push harder than its grip (Bullet alone would let
//            it reach 2 μ · load: it weighs forward impulses by one half in its friction check).
//   brakes   pedal torque / r per wheel with front bias, capped at μ · load (an ideal brake:
//            without wheel spin there is no lock-up to model)
//   friction the report's step function per axle on filtered lateral g (friction_step.h)
//   aero     drag (eq. 3) against the velocity and downforce (eq. 4) along the car's down axis,
//            both at the centre of mass; rolling resistance c_rr · m · g against the velocity

#include <memory>

#include "sim/gearbox/gearbox.h"
#include "sim/tire/friction_step.h"
#include "sim/vehicle/body_motion.h"
#include "sim/vehicle/raycast_chassis.h"
#include "sim/vehicle/vehicle.h"

namespace redline {

class PhysicsWorld;

class ClassicVehicle final : public Vehicle {
 public:
  ClassicVehicle(PhysicsWorld& world, const CarSettings& settings, const Pose& pose);

  void beforeStep(const DriverInput& input, double dt_s) override;
  void afterStep(double dt_s) override;
  [[nodiscard]] const VehicleState& state() const override { return state_; }
  void setBodyContact(const BodyContact& contact) override { state_.body_contact = contact; }
  void hash(StateHash& h) const override;
  [[nodiscard]] const CarSettings& settings() const override { return settings_; }
  void setSettings(const CarSettings& settings) override;
  void resetTo(const Pose& pose) override;
  void setForwardSpeed(double speed_mps) override;
  [[nodiscard]] const btRigidBody& chassisBody() const override { return chassis_.body(); }

  [[nodiscard]] const Gearbox& gearbox() const { return gearbox_; }
  [[nodiscard]] const FrictionStep& frictionFront() const { return friction_front_; }
  [[nodiscard]] const FrictionStep& frictionRear() const { return friction_rear_; }

 private:
  void applyDrive(double drive_torque_at_wheels_Nm, const DriverInput& input, bool hold_brake,
                  double dt_s);
  void applyBodyForces();
  void refreshState();

  CarSettings settings_;
  GearboxSettings gearbox_settings_;  // settings_.gearbox with classic.shift_time_s.
  RaycastChassis chassis_;
  Gearbox gearbox_;
  FrictionStep friction_front_;
  FrictionStep friction_rear_;
  AccelerationMeter accel_;
  Pose spawn_;
  double rpm_ = 0;
  double drive_force_N_ = 0;
  bool last_finite_ = true;
  int nan_resets_ = 0;
  VehicleState state_;
};

}  // namespace redline
