#include "sim/vehicle/car_state_snapshot.h"

#include <btBulletDynamicsCommon.h>

#include "sim/vehicle/bullet_convert.h"
#include "sim/vehicle/sim_vehicle.h"

namespace redline {
namespace {

std::array<double, 9> rows(const btMatrix3x3& m) {
  std::array<double, 9> out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(r * 3 + c)] = m[r][c];
  }
  return out;
}

btTransform transform(const Vec3& origin, const std::array<double, 9>& m) {
  auto at = [&](std::size_t i) { return static_cast<btScalar>(m[i]); };
  const btMatrix3x3 basis(at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7), at(8));
  return btTransform(basis, toBt(origin));
}

}  // namespace

CarBodySnapshot saveBody(const btRigidBody& body) {
  CarBodySnapshot s;
  const btTransform& t = body.getWorldTransform();
  s.position = toVec3(t.getOrigin());
  s.basis = rows(t.getBasis());
  s.velocity_mps = toVec3(body.getLinearVelocity());
  s.angular_velocity_radps = toVec3(body.getAngularVelocity());
  const btTransform& it = body.getInterpolationWorldTransform();
  s.interpolation_position = toVec3(it.getOrigin());
  s.interpolation_basis = rows(it.getBasis());
  s.interpolation_velocity_mps = toVec3(body.getInterpolationLinearVelocity());
  s.interpolation_angular_velocity_radps = toVec3(body.getInterpolationAngularVelocity());
  s.activation_state = body.getActivationState();
  s.deactivation_time_s = body.getDeactivationTime();
  return s;
}

void restoreBody(btRigidBody& body, const CarBodySnapshot& s) {
  // Through the centre-of-mass setter, not setWorldTransform: it also turns the inverse
  // inertia tensor into the world frame, which the next step's torques are divided by.
  body.setCenterOfMassTransform(transform(s.position, s.basis));
  body.setInterpolationWorldTransform(transform(s.interpolation_position, s.interpolation_basis));
  body.setLinearVelocity(toBt(s.velocity_mps));
  body.setAngularVelocity(toBt(s.angular_velocity_radps));
  body.setInterpolationLinearVelocity(toBt(s.interpolation_velocity_mps));
  body.setInterpolationAngularVelocity(toBt(s.interpolation_angular_velocity_radps));
  body.forceActivationState(s.activation_state);
  body.setDeactivationTime(static_cast<btScalar>(s.deactivation_time_s));
  body.clearForces();
}

CarBodySnapshot bodyAt(const Vec3& position, const std::array<double, 4>& orientation, const Vec3& velocity_mps,
                       const Vec3& angular_velocity_radps) {
  btQuaternion q(static_cast<btScalar>(orientation[0]), static_cast<btScalar>(orientation[1]),
                 static_cast<btScalar>(orientation[2]), static_cast<btScalar>(orientation[3]));
  q.normalize();
  CarBodySnapshot s;
  s.position = s.interpolation_position = position;
  s.basis = s.interpolation_basis = rows(btMatrix3x3(q));
  s.velocity_mps = s.interpolation_velocity_mps = velocity_mps;
  s.angular_velocity_radps = s.interpolation_angular_velocity_radps = angular_velocity_radps;
  s.activation_state = DISABLE_DEACTIVATION;  // As every car's chassis (chassis_body.cpp).
  return s;
}

std::optional<CarStateSnapshot> saveCarState(const Vehicle& car) {
  if (const auto* sim = dynamic_cast<const SimVehicle*>(&car)) return sim->saveState();
  return std::nullopt;
}

bool restoreCarState(Vehicle& car, const CarStateSnapshot& snapshot) {
  auto* sim = dynamic_cast<SimVehicle*>(&car);
  return sim && sim->restoreState(snapshot);
}

}  // namespace redline
