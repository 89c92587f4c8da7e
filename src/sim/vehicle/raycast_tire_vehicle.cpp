#include "sim/vehicle/raycast_tire_vehicle.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>

#include "sim/tire/brush_tire.h"
#include "sim/vehicle/raycast_bump_stop.h"

namespace redline {

double loadSensitivityFactor(const TireSettings& tire, double load_N) {
  return peakMu(tire, load_N) / tire.peak_mu;
}

void RaycastTireVehicle::updateFriction(btScalar time_step) {
  btRigidBody& body = *getRigidBody();
  std::array<btScalar, 4> mu{};
  const int wheels = std::min(getNumWheels(), 4);
  for (int i = 0; i < wheels; ++i) {
    btWheelInfo& wheel = getWheelInfo(i);
    wheel.m_wheelsSuspensionForce +=
        static_cast<btScalar>(applyBumpStop(body, wheel, tires_.bump_stop_N_per_m, time_step));
    mu[static_cast<std::size_t>(i)] = wheel.m_frictionSlip;
    if (tires_.load_sensitive && wheel.m_raycastInfo.m_isInContact) {
      const TireSettings& tire = wheel.m_bIsFrontWheel ? tires_.front_tire : tires_.rear_tire;
      wheel.m_frictionSlip *=
          static_cast<btScalar>(loadSensitivityFactor(tire, wheel.m_wheelsSuspensionForce));
    }
  }
  btRaycastVehicle::updateFriction(time_step);
  // The controls set μ each tick from the report's step function; they read it back unscaled.
  for (int i = 0; i < wheels; ++i) getWheelInfo(i).m_frictionSlip = mu[static_cast<std::size_t>(i)];
}

}  // namespace redline
