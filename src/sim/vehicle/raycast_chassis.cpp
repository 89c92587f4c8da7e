#include "sim/vehicle/raycast_chassis.h"

#include <btBulletDynamicsCommon.h>

#include "sim/vehicle/bullet_convert.h"
#include "sim/vehicle/raycast_tire_vehicle.h"
#include "sim/world/physics_world.h"

namespace redline {
namespace {

void configureWheel(btWheelInfo& info, const CarSettings& car, const RaycastWheelPlacement& w) {
  const ClassicSuspension& s = car.classic.suspension;
  const ClassicAxleSuspension& axle = w.front ? s.front : s.rear;
  info.m_chassisConnectionPointCS = toBt(w.mount);
  info.m_suspensionRestLength1 = static_cast<btScalar>(s.rest_length_m);
  info.m_wheelsRadius = static_cast<btScalar>(w.physics_radius_m);
  info.m_suspensionStiffness = static_cast<btScalar>(axle.stiffness_per_kg);
  info.m_wheelsDampingCompression = static_cast<btScalar>(axle.compression_per_kg);
  info.m_wheelsDampingRelaxation = static_cast<btScalar>(axle.relaxation_per_kg);
  info.m_maxSuspensionTravelCm = static_cast<btScalar>(s.max_travel_m * 100.0);
  info.m_maxSuspensionForce = static_cast<btScalar>(s.max_force_N);
  info.m_rollInfluence = static_cast<btScalar>(s.roll_influence);
}

RaycastTireSettings tireSettings(const CarSettings& car) {
  return {.bump_stop_N_per_m = car.classic.suspension.bump_stop_N_per_m,
          .front_tire = car.front_tire,
          .rear_tire = car.rear_tire,
          .load_sensitive = car.classic.load_sensitive_tires};
}

}  // namespace

RaycastChassis::RaycastChassis(PhysicsWorld& world, const CarSettings& car, const Pose& pose)
    : world_(world),
      geometry_(computeRaycastGeometry(car)),
      body_(world, car.chassis, car.chassis.cg_height_m - car.classic.anti_rollover.cg_lowering_m,
            geometry_.spawn_height_m, pose,
            {geometry_.tire_colliders.begin(), geometry_.tire_colliders.end()}) {

  raycaster_ = std::make_unique<btDefaultVehicleRaycaster>(&world_.dynamics());
  btRaycastVehicle::btVehicleTuning tuning;
  vehicle_ = std::make_unique<RaycastTireVehicle>(tuning, &body_.body(), raycaster_.get());
  vehicle_->setTires(tireSettings(car));
  vehicle_->setCoordinateSystem(0, 2, 1);  // right x, up z, forward y
  const btVector3 down(0, 0, -1);
  const btVector3 axle(1, 0, 0);
  for (const RaycastWheelPlacement& w : geometry_.wheels) {
    btWheelInfo& wheel =
        vehicle_->addWheel(toBt(w.mount), down, axle, static_cast<btScalar>(car.classic.suspension.rest_length_m),
                           static_cast<btScalar>(w.physics_radius_m), tuning, w.front);
    configureWheel(wheel, car, w);
  }
  world_.dynamics().addAction(vehicle_.get());
  placeAt(pose);
}

RaycastChassis::~RaycastChassis() { world_.dynamics().removeAction(vehicle_.get()); }

btRaycastVehicle& RaycastChassis::vehicle() { return *vehicle_; }
const btRaycastVehicle& RaycastChassis::vehicle() const { return *vehicle_; }

void RaycastChassis::applySuspension(const CarSettings& car) {
  // The mounts stay where the car file put them: they are part of the body. A longer rest
  // length therefore raises the car, as in the report's Figure 3.
  for (int i = 0; i < vehicle_->getNumWheels(); ++i) {
    configureWheel(vehicle_->getWheelInfo(i), car, geometry_.wheels[static_cast<std::size_t>(i)]);
  }
  vehicle_->setTires(tireSettings(car));
}

void RaycastChassis::placeAt(const Pose& pose) {
  body_.placeAt(pose);
  vehicle_->resetSuspension();
  for (int i = 0; i < vehicle_->getNumWheels(); ++i) {
    btWheelInfo& wheel = vehicle_->getWheelInfo(i);
    // btWheelInfo leaves these uninitialised until the first ray cast, and the first tick's
    // controls read them: zero them, or two runs of the same inputs can differ.
    wheel.m_wheelsSuspensionForce = 0;
    wheel.m_skidInfo = 1;
    wheel.m_raycastInfo.m_isInContact = false;
    wheel.m_raycastInfo.m_groundObject = nullptr;
    wheel.m_raycastInfo.m_contactNormalWS.setValue(0, 0, 1);
    wheel.m_raycastInfo.m_contactPointWS.setValue(0, 0, 0);
    wheel.m_raycastInfo.m_hardPointWS.setValue(0, 0, 0);
    wheel.m_raycastInfo.m_wheelDirectionWS.setValue(0, 0, -1);
    wheel.m_raycastInfo.m_wheelAxleWS.setValue(1, 0, 0);
    wheel.m_rotation = 0;
    wheel.m_deltaRotation = 0;
    wheel.m_engineForce = 0;
    wheel.m_brake = 0;
    wheel.m_steering = 0;
    vehicle_->updateWheelTransform(i, false);
  }
}

}  // namespace redline
