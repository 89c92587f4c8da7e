#include "sim/vehicle/chassis_body.h"

#include <btBulletDynamicsCommon.h>

#include "sim/vehicle/bullet_convert.h"
#include "sim/world/physics_world.h"
#include "sim/world/wall_only_contacts.h"

namespace redline {

BodyGeometry computeBodyGeometry(const ChassisSettings& c, double com_height_m) {
  BodyGeometry g;
  g.hulls = bodyHulls(c, com_height_m, kBodyHullMarginM);
  g.half_width_m = 0.5 * c.body_width_m;
  // Solid box of the body's real size: I = m/12 · (a² + b²) about each axis. The car file's
  // dimensions give it, not the collision pieces: the mass is where the car has it (engine,
  // floor, fuel), which the outline does not say, and the shape must not move the physics of a
  // car that touches nothing.
  const double lx = c.body_width_m, ly = c.body_length_m, lz = c.body_height_m - c.ground_clearance_m;
  const double m12 = c.totalMassKg() / 12.0;
  g.inertia_kg_m2 = {m12 * (ly * ly + lz * lz), m12 * (lx * lx + lz * lz),
                     m12 * (lx * lx + ly * ly)};
  return g;
}

btTransform poseTransform(const Pose& pose, double com_height_m) {
  btTransform t;
  t.setIdentity();
  // Heading is clockwise seen from above, a rotation about -z.
  t.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(-pose.heading_rad)));
  if (pose.bank_rad == 0.0) {
    t.setOrigin(toBt(pose.ground) + btVector3(0, 0, static_cast<btScalar>(com_height_m)));
    return t;
  }
  // Banked: rolled about the car's own forward axis (+y), the left side up, which tips the up
  // axis towards +x; the centre of mass stands its height above the ground along that axis.
  t.setRotation(t.getRotation() * btQuaternion(btVector3(0, 1, 0), static_cast<btScalar>(pose.bank_rad)));
  t.setOrigin(toBt(pose.ground) + t.getBasis().getColumn(2) * static_cast<btScalar>(com_height_m));
  return t;
}

ChassisBody::ChassisBody(PhysicsWorld& world, const ChassisSettings& chassis, double com_height_m,
                         double spawn_height_m, const Pose& pose, const std::vector<TireCollider>& tires)
    : world_(world), geometry_(computeBodyGeometry(chassis, com_height_m)),
      spawn_height_m_(spawn_height_m) {
  shape_ = std::make_unique<btCompoundShape>();
  btTransform local;
  local.setIdentity();
  // The pieces' corners are already relative to the centre of mass, which sits low in them.
  for (const std::vector<Vec3>& corners : geometry_.hulls.pieces) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Vec3& p : corners) hull->addPoint(toBt(p), false);
    hull->recalcLocalAabb();
    hull->setMargin(static_cast<btScalar>(kBodyHullMarginM));
    shape_->addChildShape(local, hull.get());
    pieces_.push_back(std::move(hull));
  }
  // The tires after the body's pieces. They add no mass: the inertia below is the whole car's,
  // given, not summed from the shapes.
  for (const TireCollider& tire : tires) {
    auto cylinder = std::make_unique<btCylinderShapeX>(btVector3(
        static_cast<btScalar>(tire.half_width_m), static_cast<btScalar>(tire.radius_m),
        static_cast<btScalar>(tire.radius_m)));
    markWallOnly(*cylinder);
    local.setOrigin(toBt(tire.centre));
    shape_->addChildShape(local, cylinder.get());
    tires_.push_back(std::move(cylinder));
  }

  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(chassis.totalMassKg()), nullptr,
                                                shape_.get(), toBt(geometry_.inertia_kg_m2));
  info.m_startWorldTransform = poseTransform(pose, spawn_height_m_);
  info.m_friction = 0.5f;  // Body sliding on a wall or the road (-).
  info.m_restitution = 0.1f;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);
  // Swept-sphere continuous collision for fast motion: engaged when a tick moves the body more
  // than a quarter of its half width.
  const auto half_width = static_cast<btScalar>(geometry_.half_width_m);
  body_->setCcdMotionThreshold(0.25f * half_width);
  body_->setCcdSweptSphereRadius(0.8f * half_width);
  world_.dynamics().addRigidBody(body_.get());
}

ChassisBody::~ChassisBody() { world_.dynamics().removeRigidBody(body_.get()); }

void ChassisBody::placeAt(const Pose& pose) {
  body_->setWorldTransform(poseTransform(pose, spawn_height_m_));
  body_->setInterpolationWorldTransform(body_->getWorldTransform());
  body_->setLinearVelocity(btVector3(0, 0, 0));
  body_->setAngularVelocity(btVector3(0, 0, 0));
  body_->clearForces();
}

}  // namespace redline
