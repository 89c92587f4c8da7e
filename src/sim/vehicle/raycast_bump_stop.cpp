#include "sim/vehicle/raycast_bump_stop.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>

namespace redline {

double bumpStopCompressionM(const btWheelInfo& wheel) {
  const btWheelInfo::RaycastInfo& ray = wheel.m_raycastInfo;
  if (!ray.m_isInContact) return 0.0;
  // Bullet keeps the point where the ray met the ground, beside the length it clamped.
  const double hit_m = (ray.m_contactPointWS - ray.m_hardPointWS).dot(ray.m_wheelDirectionWS);
  const double length_m = hit_m - wheel.m_wheelsRadius;
  const double stop_m = wheel.getSuspensionRestLength() - 0.01 * wheel.m_maxSuspensionTravelCm;
  return std::max(0.0, stop_m - length_m);
}

double applyBumpStop(btRigidBody& body, const btWheelInfo& wheel, double rate_N_per_m, double dt_s) {
  const double force_N = rate_N_per_m * bumpStopCompressionM(wheel);
  if (force_N <= 0) return 0.0;
  const btWheelInfo::RaycastInfo& ray = wheel.m_raycastInfo;
  body.applyImpulse(ray.m_contactNormalWS * static_cast<btScalar>(force_N * dt_s),
                    ray.m_contactPointWS - body.getCenterOfMassPosition());
  return force_N;
}

}  // namespace redline
