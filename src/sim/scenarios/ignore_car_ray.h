#pragma once
// A closest-hit ray that passes through one car's own body: what a proving-ground meter casts
// down from a wheel's hub to find the road under it (rollover_meter, steer_sequence_trace).

#include <btBulletDynamicsCommon.h>

namespace redline {

struct IgnoreCarRay final : btCollisionWorld::ClosestRayResultCallback {
  IgnoreCarRay(const btVector3& from, const btVector3& to, const btCollisionObject* car)
      : ClosestRayResultCallback(from, to), car_(car) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return proxy->m_clientObject != car_ && ClosestRayResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* car_;
};

}  // namespace redline
