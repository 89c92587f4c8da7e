#pragma once
// The car's body as a Bullet rigid body: a compound of convex pieces with the car's outline
// (sim/vehicle/body_hulls.h), the centre of mass at its given height, inertia of a solid box of
// the body's size, whatever the shape. Both vehicle models build on it. Continuous collision is on, so a car at 330 km/h (0.38 m per tick at 240 Hz)
// cannot pass through a thin wall between two ticks.

#include <memory>
#include <vector>

#include "core/vec3.h"
#include "sim/vehicle/body_hulls.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/pose.h"

class btCollisionShape;
class btCompoundShape;
class btRigidBody;
class btTransform;

namespace redline {

class PhysicsWorld;

/// Bullet's collision margin round each convex piece of the body (m); the pieces are inset by it.
inline constexpr double kBodyHullMarginM = 0.02;

struct BodyGeometry {
  BodyHulls hulls;          ///< The collision body's convex pieces, inset by kBodyHullMarginM.
  double half_width_m = 0;  ///< Half the body's width (m), for the continuous-collision sphere.
  Vec3 inertia_kg_m2;       ///< Principal moments about x, y, z (kg·m²).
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
  /// `tires`: wall-only tire colliders added to the compound shape after the body's pieces.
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
  std::vector<std::unique_ptr<btCollisionShape>> pieces_;
  std::vector<std::unique_ptr<btCollisionShape>> tires_;
  std::unique_ptr<btCompoundShape> shape_;
  std::unique_ptr<btRigidBody> body_;
};

/// World transform of a resting car's CoM at `pose` with the given CoM height.
btTransform poseTransform(const Pose& pose, double com_height_m);

}  // namespace redline
