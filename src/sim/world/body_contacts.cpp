#include "sim/world/body_contacts.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

namespace redline {

namespace {

// A point in touch: within a centimetre (PhysicsWorld::touchingPairs' test). Bullet keeps
// points out to its breaking threshold (2 cm) for the next tick's warm start.
constexpr btScalar kTouchM = 0.01f;

Vec3 toVec3(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// A body's velocity at a world point: v + ω × (p − x_cm). Static bodies have none.
btVector3 velocityAt(const btCollisionObject& object, const btVector3& p) {
  const btRigidBody* rigid = btRigidBody::upcast(&object);
  if (rigid == nullptr) return btVector3(0, 0, 0);
  return rigid->getVelocityInLocalPoint(p - rigid->getCenterOfMassPosition());
}

}  // namespace

BodyContact bodyContactOf(btDispatcher& dispatcher, const btRigidBody& body, double dt_s) {
  BodyContact report;
  btScalar strongest = -1;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool car_is_a = manifold->getBody0() == &body;
    if (!car_is_a && manifold->getBody1() != &body) continue;
    const btCollisionObject& other = *(car_is_a ? manifold->getBody1() : manifold->getBody0());
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      if (point.getDistance() > kTouchM) continue;
      report.touching = true;
      report.normal_impulse_Ns += point.getAppliedImpulse();
      // The strongest point; before any impulse, the deepest (a point the solver found already
      // separating has none).
      const btScalar strength = point.getAppliedImpulse() > 0 ? point.getAppliedImpulse() : -point.getDistance() * 1e-6f;
      if (strength <= strongest) continue;
      strongest = strength;
      // Bullet's normal is on B, pointing towards A: into the car where the car is A.
      const btVector3 normal = car_is_a ? point.m_normalWorldOnB : -point.m_normalWorldOnB;
      const btVector3 on_other = car_is_a ? point.getPositionWorldOnB() : point.getPositionWorldOnA();
      const btVector3 relative = velocityAt(body, on_other) - velocityAt(other, on_other);
      const btVector3 sliding = relative - normal * relative.dot(normal);
      report.point = toVec3(on_other);
      report.normal = toVec3(normal);
      report.sliding_velocity_mps = toVec3(sliding);
      report.sliding_speed_mps = sliding.length();
    }
  }
  report.normal_force_N = dt_s > 0 ? report.normal_impulse_Ns / dt_s : 0;
  return report;
}

}  // namespace redline
