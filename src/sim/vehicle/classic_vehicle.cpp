#include "sim/vehicle/classic_vehicle.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "sim/aero/aero.h"
#include "sim/engine/classic_engine.h"
#include "sim/vehicle/bullet_convert.h"

namespace redline {
namespace {

// Below this speed rolling resistance fades out linearly, so a parked car feels no force that
// would make it creep or jitter (m/s).
constexpr double kRollingFadeSpeedMps = 0.5;

}  // namespace

namespace {
// The car's gearbox with the classic model's own shift duration, and the report's automatic
// rules: the shift map is the sim model's (a car file or the game may ask for it).
GearboxSettings classicGearbox(const CarSettings& car) {
  GearboxSettings g = car.gearbox;
  g.shift_time_s = car.classic.shift_time_s;
  g.shift_map = false;
  return g;
}
}  // namespace

ClassicVehicle::ClassicVehicle(PhysicsWorld& world, const CarSettings& settings, const Pose& pose)
    : settings_(settings),
      gearbox_settings_(classicGearbox(settings_)),
      chassis_(world, settings_, pose),
      gearbox_(gearbox_settings_),
      accel_(settings_.classic.lateral_accel_filter_s),
      spawn_(pose) {
  refreshState();
}

void ClassicVehicle::beforeStep(const DriverInput& raw_input, double dt_s) {
  const DriverInput in = sanitized(raw_input);
  state_.brake_input = in.brake;  // For the stop lights only: the physics reads `in`.
  btRigidBody& body = chassis_.body();
  const btMatrix3x3& basis = body.getWorldTransform().getBasis();
  const double forward_speed = body.getLinearVelocity().dot(basis.getColumn(1));

  // Road speed seen by the engine, through the axle that carries most of the drive.
  const bool front_reference = settings_.drivetrain.front_drive_fraction > 0.5;
  const double reference_radius = front_reference ? settings_.front_wheel.rolling_radius_m
                                                  : settings_.rear_wheel.rolling_radius_m;
  const double wheel_speed = forward_speed / reference_radius;

  const GearboxOutput gear_out = gearbox_.update(
      gearbox_settings_,
      {.request = in.gear,
       .wheel_speed_radps = wheel_speed,
       .forward_speed_mps = forward_speed,
       .limiter_rpm = settings_.engine.limiter_rpm},
      dt_s);
  const ClassicEngineOutput engine =
      classicEngine(settings_.engine, gearbox_settings_, gearbox_, wheel_speed, in.throttle);
  rpm_ = engine.rpm;

  // Friction first: the drive and brake caps below use this tick's coefficients.
  const double lat_g = accel_.lateralG();
  const double mu_front = friction_front_.update(settings_.classic.friction_front, lat_g);
  if (in.handbrake) friction_rear_.forceSlide();
  const double mu_rear = in.handbrake ? friction_rear_.mu(settings_.classic.friction_rear)
                                      : friction_rear_.update(settings_.classic.friction_rear, lat_g);
  btRaycastVehicle& vehicle = chassis_.vehicle();
  for (int i = 0; i < 4; ++i) {
    vehicle.getWheelInfo(i).m_frictionSlip = static_cast<btScalar>(i < 2 ? mu_front : mu_rear);
  }

  const double wheel_torque = engine.torque_Nm *
                              Gearbox::overallRatio(settings_.gearbox, gearbox_.gear()) *
                              settings_.gearbox.efficiency;
  applyDrive(wheel_torque, in, gear_out.hold_brake, dt_s);

  // Bullet's positive steering turns left about the up axis; ours turns right.
  const double steer = in.steer * settings_.steering.max_angle_rad;
  vehicle.setSteeringValue(static_cast<btScalar>(-steer), 0);
  vehicle.setSteeringValue(static_cast<btScalar>(-steer), 1);

  applyBodyForces();
}

void ClassicVehicle::applyDrive(double wheel_torque_Nm, const DriverInput& in, bool hold_brake,
                                double dt_s) {
  btRaycastVehicle& vehicle = chassis_.vehicle();
  const double front_share = settings_.drivetrain.front_drive_fraction;
  const double pedal = std::max(static_cast<double>(in.brake), hold_brake ? 1.0 : 0.0);
  drive_force_N_ = 0;
  for (int i = 0; i < 4; ++i) {
    btWheelInfo& wheel = vehicle.getWheelInfo(i);
    const bool front = i < 2;
    const double radius = front ? settings_.front_wheel.rolling_radius_m
                                : settings_.rear_wheel.rolling_radius_m;
    const double grip_N = wheel.m_frictionSlip * wheel.m_wheelsSuspensionForce;
    const double share = front ? front_share : 1.0 - front_share;
    double drive_N = 0.5 * share * wheel_torque_Nm / radius;
    drive_N = wheel.m_raycastInfo.m_isInContact ? std::clamp(drive_N, -grip_N, grip_N) : 0.0;

    const double bias = front ? settings_.brakes.front_bias : 1.0 - settings_.brakes.front_bias;
    double brake_N = std::min(0.5 * pedal * bias * settings_.brakes.max_torque_Nm / radius, grip_N);
    if (in.handbrake && !front) brake_N = grip_N;

    // btRaycastVehicle brakes only a wheel with no engine force, and takes the brake as the
    // largest impulse (N·s) the wheel may apply this step.
    if (brake_N > 0) {
      vehicle.applyEngineForce(0, i);
      vehicle.setBrake(static_cast<btScalar>(brake_N * dt_s), i);
    } else {
      vehicle.applyEngineForce(static_cast<btScalar>(drive_N), i);
      vehicle.setBrake(0, i);
      drive_force_N_ += drive_N;
    }
  }
}

void ClassicVehicle::applyBodyForces() {
  btRigidBody& body = chassis_.body();
  const btVector3 velocity = body.getLinearVelocity();
  const double speed = velocity.length();
  btVector3 force(0, 0, 0);
  if (speed > 1e-3) {
    const btVector3 against = -velocity / static_cast<btScalar>(speed);
    double resist = dragForceN(settings_.aero, speed);
    if (state_.wheels_in_contact > 0) {
      const double fade = std::min(1.0, speed / kRollingFadeSpeedMps);
      const double c_rr = 0.5 * (settings_.front_tire.rolling_resistance_coefficient +
                                 settings_.rear_tire.rolling_resistance_coefficient);
      resist += fade * c_rr * settings_.chassis.totalMassKg() * units::kGravity *
                state_.wheels_in_contact / 4.0;
    }
    force += against * static_cast<btScalar>(resist);
  }
  const btVector3 up = body.getWorldTransform().getBasis().getColumn(2);
  force -= up * static_cast<btScalar>(downforceN(settings_.aero, speed));
  body.applyCentralForce(force);
}

void ClassicVehicle::afterStep(double dt_s) {
  const btRigidBody& body = chassis_.body();
  if (!bodyIsFinite(body)) {
    // Caught at the tick it appears: the car goes back to its spawn point, the event is counted.
    ++nan_resets_;
    resetTo(spawn_);
    return;
  }
  accel_.update(body, dt_s);
  refreshState();
}

void ClassicVehicle::refreshState() {
  VehicleState& s = state_;
  readBodyMotion(chassis_.body(), s);
  s.lateral_accel_g = accel_.lateralG();
  s.longitudinal_accel_g = accel_.longitudinalG();
  s.engine_rpm = rpm_;
  s.gear = gearbox_.gear();
  s.target_gear = gearbox_.targetGear();
  s.shifting = gearbox_.shifting();
  s.drive_force_N = drive_force_N_;
  s.nan_resets = nan_resets_;

  const btRaycastVehicle& vehicle = chassis_.vehicle();
  const RaycastGeometry& geometry = chassis_.geometry();
  s.wheels_in_contact = 0;
  for (int i = 0; i < 4; ++i) {
    const btWheelInfo& wheel = vehicle.getWheelInfo(i);
    const RaycastWheelPlacement& place = geometry.wheels[static_cast<std::size_t>(i)];
    WheelState& w = s.wheels[static_cast<std::size_t>(i)];
    const auto& ray = wheel.m_raycastInfo;
    w.in_contact = ray.m_isInContact;
    w.visual_radius_m = place.visual_radius_m;
    w.suspension_length_m = ray.m_suspensionLength;
    w.load_N = ray.m_isInContact ? wheel.m_wheelsSuspensionForce : 0.0;
    w.steer_rad = -wheel.m_steering;
    w.spin_rad = wheel.m_rotation * place.physics_radius_m / place.visual_radius_m;
    w.sliding = (i < 2 ? friction_front_ : friction_rear_).sliding();
    const btVector3 hub = ray.m_isInContact
                              ? ray.m_contactPointWS +
                                    ray.m_contactNormalWS * static_cast<btScalar>(place.visual_radius_m)
                              : ray.m_hardPointWS + ray.m_wheelDirectionWS * ray.m_suspensionLength;
    w.visual_centre = toVec3(hub);
    if (w.in_contact) ++s.wheels_in_contact;
  }
}

void ClassicVehicle::hash(StateHash& h) const {
  hashBody(chassis_.body(), h);
  const btRaycastVehicle& vehicle = chassis_.vehicle();
  for (int i = 0; i < vehicle.getNumWheels(); ++i) {
    const btWheelInfo& wheel = vehicle.getWheelInfo(i);
    h.add(wheel.m_raycastInfo.m_suspensionLength);
    h.add(wheel.m_rotation);
    h.add(wheel.m_suspensionRelativeVelocity);
    h.add(wheel.m_raycastInfo.m_isInContact);
  }
  gearbox_.hash(h);
  friction_front_.hash(h);
  friction_rear_.hash(h);
  accel_.hash(h);
  h.add(rpm_);
  h.add(nan_resets_);
}

void ClassicVehicle::setSettings(const CarSettings& settings) {
  // Mass, dimensions and wheel geometry belong to the body; a new car is needed to change them.
  // Everything the tuning panel offers (suspension, aero, friction, gearbox, engine) applies here.
  settings_ = settings;
  gearbox_settings_ = classicGearbox(settings_);
  chassis_.applySuspension(settings_);
}

void ClassicVehicle::resetTo(const Pose& pose) {
  chassis_.placeAt(pose);
  gearbox_.reset(gearbox_settings_);
  friction_front_.reset();
  friction_rear_.reset();
  accel_.reset();
  rpm_ = settings_.engine.idle_rpm;
  drive_force_N_ = 0;
  refreshState();
}

void ClassicVehicle::setForwardSpeed(double speed_mps) {
  btRigidBody& body = chassis_.body();
  const btVector3 v = body.getWorldTransform().getBasis().getColumn(1) * static_cast<btScalar>(speed_mps);
  body.setLinearVelocity(v);
  body.setAngularVelocity(btVector3(0, 0, 0));
  const double reference_radius = settings_.drivetrain.front_drive_fraction > 0.5
                                      ? settings_.front_wheel.rolling_radius_m
                                      : settings_.rear_wheel.rolling_radius_m;
  if (gearbox_settings_.mode == ShiftMode::Automatic && gearbox_.gear() >= 1) {
    gearbox_.engage(Gearbox::gearForSpeed(gearbox_settings_, speed_mps / reference_radius));
  }
  accel_.reset(toVec3(v));
  refreshState();
}

}  // namespace redline
