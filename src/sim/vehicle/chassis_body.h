#pragma once
// The car's body as a Bullet rigid body: a box from the ground clearance to the roof, the centre
// of mass at its given height, inertia of a solid box of the body's size. Both vehicle models
// build on it. Continuous collision is on, so a car at 330 km/h (0.38 m per tick at 240 Hz)
// cannot pass through a thin wall between two ticks.

#include <memory>
#include <vector>

#include "core/vec3.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/pose.h"

class btCollisionShape;
class btCompoundShape;
class btRigidBody;
class btTransform;

namespace redline {

class PhysicsWorld;

/// The collision box's bottom sits this far above the car's real floor (m); see chassis_body.cpp.
inline constexpr double kFloorMarginM = 0.10;

struct BodyGeometry {
  Vec3 half_extents;     ///< Collision box half sizes (m).
  Vec3 centre;           ///< Box centre relative to the centre of mass (m).
  Vec3 inertia_kg_m2;    ///< Principal moments about x, y, z (kg·m²).
};

/// A tire's collision volume on the body: a cylinder about the body's x axis (the axle) that meets
/// walls only (sim/world/wall_only_contacts.h); the rays carry the car on the road.
struct TireCollider {
  Vec3 centre;              ///< Hub relative to the centre of mass (m).
  double radius_m = 0;      ///< The tire's radius (m).
  double half_width_m = 0;  ///< Half the tire's section width (m).
};

/// `com_height_m`: height of the centre of mass above the ground in the car's design geometry.
BodyGeometry computeBodyGeometry(const ChassisSettings& chassis, double com_height_m);

class ChassisBody {
 public:
  /// `tires`: wall-only tire colliders added to the box as children 1.. of its compound shape.
  ChassisBody(PhysicsWorld& world, const ChassisSettings& chassis, double com_height_m,
              double spawn_height_m, const Pose& pose, const std::vector<TireCollider>& tires = {});
  ~ChassisBody();
  ChassisBody(const ChassisBody&) = delete;
  ChassisBody& operator=(const ChassisBody&) = delete;

  [[nodiscard]] btRigidBody& body() { return *body_; }
  [[nodiscard]] const btRigidBody& body() const { return *body_; }
  [[nodiscard]] const BodyGeometry& geometry() const { return geometry_; }
  [[nodiscard]] PhysicsWorld& world() { return world_; }

  /// At rest at `pose`, upright, the centre of mass `spawn_height_m` above the ground.
  void placeAt(const Pose& pose);

 private:
  PhysicsWorld& world_;
  BodyGeometry geometry_;
  double spawn_height_m_;
  std::unique_ptr<btCollisionShape> box_;
  std::vector<std::unique_ptr<btCollisionShape>> tires_;
  std::unique_ptr<btCompoundShape> shape_;
  std::unique_ptr<btRigidBody> body_;
};

/// World transform of a resting car's CoM at `pose` with the given CoM height.
btTransform poseTransform(const Pose& pose, double com_height_m);

}  // namespace redline
