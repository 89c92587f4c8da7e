#pragma once
// A chassis rigid body with a btRaycastVehicle on it, built from the car's geometry and added to
// a world; removed again on destruction. The classic model drives one; the benchmark's baseline
// drives another with nothing of ours on top, so both carry the same body on the same wheels.

#include <memory>

#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/chassis_body.h"
#include "sim/vehicle/pose.h"
#include "sim/vehicle/raycast_geometry.h"

class btDefaultVehicleRaycaster;
class btRaycastVehicle;

namespace redline {
class RaycastTireVehicle;
}
class btRigidBody;

namespace redline {

class PhysicsWorld;

class RaycastChassis {
 public:
  RaycastChassis(PhysicsWorld& world, const CarSettings& car, const Pose& pose);
  ~RaycastChassis();
  RaycastChassis(const RaycastChassis&) = delete;
  RaycastChassis& operator=(const RaycastChassis&) = delete;

  [[nodiscard]] btRigidBody& body() { return body_.body(); }
  [[nodiscard]] const btRigidBody& body() const { return body_.body(); }
  [[nodiscard]] btRaycastVehicle& vehicle();
  [[nodiscard]] const btRaycastVehicle& vehicle() const;
  [[nodiscard]] const RaycastGeometry& geometry() const { return geometry_; }

  /// Re-reads spring, damper and rest-length settings into the existing wheels (tuning).
  void applySuspension(const CarSettings& car);
  /// At rest at `pose`, upright, suspension reset.
  void placeAt(const Pose& pose);

 private:
  PhysicsWorld& world_;
  RaycastGeometry geometry_;
  ChassisBody body_;
  std::unique_ptr<btDefaultVehicleRaycaster> raycaster_;
  std::unique_ptr<RaycastTireVehicle> vehicle_;
};

}  // namespace redline
