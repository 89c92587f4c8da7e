#include "sim/scenarios/rollover_meter.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>

#include "sim/scenarios/ignore_car_ray.h"
#include "sim/vehicle/bullet_convert.h"

namespace redline {
namespace {
// Farther than any wheel of a car still on its wheels can be above the road (m); a wheel with
// nothing under it within this reads this.
constexpr double kLiftRayM = 3.0;

}  // namespace

void RolloverMeter::update(Simulation& sim, int car) {
  const Vehicle& vehicle = sim.vehicle(car);
  const VehicleState& s = vehicle.state();
  min_up_z_ = std::min(min_up_z_, s.up_z);
  for (const WheelState& w : s.wheels) {
    if (w.in_contact) continue;
    const btVector3 from = toBt(w.visual_centre);
    const btVector3 to = from - btVector3(0, 0, static_cast<btScalar>(kLiftRayM));
    IgnoreCarRay ray(from, to, &vehicle.chassisBody());
    sim.world().dynamics().rayTest(from, to, ray);
    const double below = ray.hasHit() ? ray.m_closestHitFraction * kLiftRayM : kLiftRayM;
    max_lift_m_ = std::max(max_lift_m_, below - w.visual_radius_m);
  }
}

}  // namespace redline
