#include "sim/scenarios/steer_sequence_trace.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/scenarios/ignore_car_ray.h"
#include "sim/vehicle/bullet_convert.h"

namespace redline {
namespace {
constexpr double kRayM = 3.0;  // As far below a hub as a ray looks for the ground (m).

std::string format(const char* fmt, auto... args) {
  char text[256];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}
}  // namespace

std::string traceHeader() {
  std::string h = "tick,z_m,up_z,roll_deg,pitch_deg,roll_rate_degps,speed_kmh,lat_g,yaw_degps";
  for (const char* w : {"fl", "fr", "rl", "rr"}) {
    h += format(",%s_contact,%s_load_N,%s_susp_m,%s_lift_mm,%s_ground_nz,%s_ground_z_m", w, w, w, w, w, w);
  }
  return h + ",contacts";
}

std::string traceTick(Simulation& sim, std::size_t tick, int car) {
  const Vehicle& vehicle = sim.vehicle(car);
  const VehicleState& s = vehicle.state();
  const btRigidBody& body = vehicle.chassisBody();
  const btTransform& x = body.getWorldTransform();
  const btMatrix3x3& b = x.getBasis();
  // Car axes: x right, y forward, z up (vehicle_state.cpp's forwardAxis is the second column).
  const btVector3 right = b.getColumn(0), forward = b.getColumn(1);
  const double deg = 180.0 / M_PI;
  const double roll = std::asin(std::clamp<double>(right.z(), -1, 1)) * deg;  // > 0: right side up.
  const double pitch = std::asin(std::clamp<double>(forward.z(), -1, 1)) * deg;
  const double roll_rate = body.getAngularVelocity().dot(forward) * deg;
  std::string line = format("%zu,%.3f,%.4f,%.2f,%.2f,%.1f,%.1f,%.2f,%.1f", tick, s.position.z, s.up_z, roll,
                            pitch, roll_rate, groundSpeedMps(s) * 3.6, s.lateral_accel_g,
                            s.yaw_rate_radps * deg);
  for (const WheelState& w : s.wheels) {
    const btVector3 from = toBt(w.visual_centre);
    const btVector3 to = from - btVector3(0, 0, static_cast<btScalar>(kRayM));
    IgnoreCarRay ray(from, to, &body);
    sim.world().dynamics().rayTest(from, to, ray);
    const double below = ray.hasHit() ? ray.m_closestHitFraction * kRayM : kRayM;
    const double lift = w.in_contact ? 0.0 : below - w.visual_radius_m;
    const double nz = ray.hasHit() ? ray.m_hitNormalWorld.normalized().z() : 0.0;
    const double gz = ray.hasHit() ? ray.m_hitPointWorld.z() : 0.0;
    line += format(",%d,%.0f,%.3f,%.1f,%.3f,%.3f", w.in_contact ? 1 : 0, w.load_N, w.suspension_length_m,
                   1000.0 * lift, nz, gz);
  }
  // The chassis's contact points: child index, the point in the body's frame (x right, y
  // forward, z up from the centre of mass), the normal's z (pointing at the car), the impulse.
  std::string contacts;
  btCollisionDispatcher* dispatcher = static_cast<btCollisionDispatcher*>(sim.world().dynamics().getDispatcher());
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool car0 = manifold->getBody0() == &body;
    if (!car0 && manifold->getBody1() != &body) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() > 0.01) continue;
      const btVector3 world = car0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      const btVector3 local = x.invXform(world);
      const btVector3 n = car0 ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB;  // Towards the car.
      if (!contacts.empty()) contacts += ';';
      contacts += format("child%d@(%.2f %.2f %.2f) nz%.2f J%.1f", car0 ? pt.m_index0 : pt.m_index1, local.x(),
                         local.y(), local.z(), n.z(), pt.getAppliedImpulse());
    }
  }
  return line + "," + contacts;
}

}  // namespace redline
