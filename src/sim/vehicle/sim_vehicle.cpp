#include "sim/vehicle/sim_vehicle.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/hypot_bound.h"
#include "core/units.h"
#include "sim/aero/aero.h"
#include "sim/suspension/suspension.h"
#include "sim/tire/brush_tire.h"
#include "sim/tire/tire_on_surface.h"
#include "sim/vehicle/bullet_convert.h"
#include "sim/world/physics_world.h"

namespace redline {
namespace {

// Contact-patch damping fades out linearly up to this speed; above it the slips' own
// relaxation (rate |v|/σ) damps the tire (m/s).
constexpr double kLowSpeedDampingFadeMps = 3.0;
constexpr double kLowSpeedDampingRatio = 0.7;
// Slip the assists read is relative to at least this speed (m/s).
constexpr double kSensorMinSpeedMps = 3.0;
// The transient slips are held within this multiple of the sliding onset (tire_slip.h).
constexpr double kSlipLimitOverOnset = 3.0;

const SuspensionSettings& axleSuspension(const CarSettings& car, bool front) {
  return front ? car.sim.front_suspension : car.sim.rear_suspension;
}
const TireSettings& axleTire(const CarSettings& car, bool front) {
  return front ? car.front_tire : car.rear_tire;
}
const WheelSettings& axleWheel(const CarSettings& car, bool front) {
  return front ? car.front_wheel : car.rear_wheel;
}

}  // namespace

std::array<SimWheelPlacement, 4> computeSimPlacements(const CarSettings& car) {
  const ChassisSettings& c = car.chassis;
  std::array<SimWheelPlacement, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) {
    const bool front = i < 2;
    SimWheelPlacement& w = out[i];
    w.front = front;
    w.radius_m = axleWheel(car, front).rolling_radius_m;
    const double axle_share = front ? c.front_weight_fraction : 1.0 - c.front_weight_fraction;
    w.static_load_N = 0.5 * axle_share * c.totalMassKg() * units::kGravity;
    const SuspensionSettings& s = axleSuspension(car, front);
    const double sag = staticCompressionM(s, w.static_load_N);
    const double track = front ? c.track_front_m : c.track_rear_m;
    w.mount.x = (i % 2 == 1 ? 0.5 : -0.5) * track;
    w.mount.y = front ? c.cgToFrontAxleM() : -c.cgToRearAxleM();
    // At rest the hub sits one rolling radius up, the mount a sagged spring above it.
    w.mount.z = w.radius_m + (s.rest_length_m - sag) - c.cg_height_m;
  }
  return out;
}

SimVehicle::SimVehicle(PhysicsWorld& world, const CarSettings& settings, const Pose& pose)
    : settings_(settings),
      placement_(computeSimPlacements(settings_)),
      body_(world, settings_.chassis, settings_.chassis.cg_height_m, settings_.chassis.cg_height_m,
            pose),
      driveline_(settings_),
      gearbox_(settings_.gearbox),
      accel_(settings_.classic.lateral_accel_filter_s),
      spawn_(pose) {
  for (std::size_t i = 0; i < 4; ++i) {
    spin_[i].inertia_kg_m2 = axleWheel(settings_, i < 2).inertia_kg_m2;
  }
  refreshState();
}

void SimVehicle::castWheels() {
  btRigidBody& body = body_.body();
  const btTransform& t = body.getWorldTransform();
  const btVector3 up = t.getBasis().getColumn(2);
  const btVector3 com = t.getOrigin();
  const btVector3 v = body.getLinearVelocity();
  const btVector3 w = body.getAngularVelocity();
  std::array<btVector3, 4> mounts, tos;
  std::array<double, 4> reaches{};
  btVector3 low = t.getOrigin(), high = t.getOrigin();
  for (std::size_t i = 0; i < 4; ++i) {
    const SimWheelPlacement& place = placement_[i];
    mounts[i] = t * toBt(place.mount);
    reaches[i] = axleSuspension(settings_, place.front).rest_length_m + place.radius_m;
    tos[i] = mounts[i] - up * static_cast<btScalar>(reaches[i]);
    for (const btVector3& end : {mounts[i], tos[i]}) {
      low.setMin(end);
      high.setMax(end);
    }
  }
  PhysicsWorld& world = body_.world();
  world.gatherNearby(low, high, &body, nearby_);
  for (std::size_t i = 0; i < 4; ++i) {
    const SimWheelPlacement& place = placement_[i];
    const SuspensionSettings& s = axleSuspension(settings_, place.front);
    Contact& c = contact_[i];
    const btVector3& mount = mounts[i];
    const double reach = reaches[i];
    const RayHit ray = world.rayTest(mount, tos[i], &body, nearby_);
    c.hit = ray.hit;
    c.surface = ray.surface;
    if (!c.hit) {
      c.compression_m = 0;
      c.compression_rate_mps = 0;
      continue;
    }
    const double length = ray.fraction * reach - place.radius_m;
    c.compression_m = s.rest_length_m - length;
    c.point = toVec3(ray.point);
    c.normal = toVec3(ray.normal.normalized());
    // The mount moving down compresses the spring (the ground is static).
    c.compression_rate_mps = -(v + w.cross(mount - com)).dot(up);
  }
}

void SimVehicle::computeLoads() {
  for (std::size_t axle = 0; axle < 2; ++axle) {
    Contact& left = contact_[2 * axle];
    Contact& right = contact_[2 * axle + 1];
    const SuspensionSettings& s = axleSuspension(settings_, axle == 0);
    const double arb = s.anti_roll_N_per_m * (std::max(0.0, left.compression_m) -
                                              std::max(0.0, right.compression_m));
    left.load_N = left.hit ? suspensionForceN(s, left.compression_m, left.compression_rate_mps, arb) : 0;
    right.load_N =
        right.hit ? suspensionForceN(s, right.compression_m, right.compression_rate_mps, -arb) : 0;
  }
  // Wheel frames and contact-point velocities.
  const btRigidBody& body = body_.body();
  const btMatrix3x3& basis = body.getWorldTransform().getBasis();
  const btVector3 f = basis.getColumn(1);
  const btVector3 r = basis.getColumn(0);
  const btVector3 com = body.getWorldTransform().getOrigin();
  double cos_sin_of = std::numeric_limits<double>::quiet_NaN(), cos_delta = 1, sin_delta = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    Contact& c = contact_[i];
    if (!c.hit) continue;
    const double delta = steer_[i];
    // The two front wheels share one angle and the rear ones have none: cos and sin once for
    // the pair (the same values; libm's are pure), and for zero their exact 1 and 0.
    if (!(delta == cos_sin_of)) {
      cos_sin_of = delta;
      cos_delta = delta == 0.0 ? 1.0 : std::cos(delta);
      sin_delta = delta == 0.0 ? delta : std::sin(delta);  // sin(±0) is ±0.
    }
    const btVector3 heading = f * static_cast<btScalar>(cos_delta) + r * static_cast<btScalar>(sin_delta);
    const btVector3 n = toBt(c.normal);
    const btVector3 x = (heading - n * heading.dot(n)).normalized();
    const btVector3 y = x.cross(n);
    c.forward = toVec3(x);
    c.right = toVec3(y);
    const btVector3 v = body.getLinearVelocity() + body.getAngularVelocity().cross(toBt(c.point) - com);
    c.vx = v.dot(x);
    c.vy = v.dot(y);
  }
}

void SimVehicle::integrateWheels(const DriverInput& in, bool hold_brake, double forward_speed_mps,
                                 double dt_s) {
  const CarSettings& car = settings_;
  const int substeps = std::max(1, car.sim.substeps);
  const double h = dt_s / substeps;
  const std::array<double, 4> shares = Driveline::shares(car);

  // Assists act on this tick's pedals from the wheels' slip as wheel-speed sensors see it:
  // (ωr − v)/|v|, with the speed floored so that a standing start still reads its wheelspin.
  std::array<double, 4> kappa{};
  double max_driven = -1e9;
  for (std::size_t i = 0; i < 4; ++i) {
    const Contact& c = contact_[i];
    kappa[i] = c.hit ? (spin_[i].omega_radps * placement_[i].radius_m - c.vx) /
                           std::max(std::fabs(c.vx), kSensorMinSpeedMps)
                     : 0.0;
    if (shares[i] > 0) max_driven = std::max(max_driven, kappa[i]);
  }
  const double speed = body_.body().getLinearVelocity().length();
  const std::array<double, 4>& abs = abs_.update(car.sim.assists, kappa, speed, dt_s);
  // Stability control off: nothing to read, and its filter held at rest as update() would.
  StabilityOutput esc;
  if (car.sim.assists.stability_control) {
    const btRigidBody& rb = body_.body();
    const btVector3 up_axis = rb.getWorldTransform().getBasis().getColumn(2);
    esc = esc_.update(car, {.speed_mps = forward_speed_mps, .steer_rad = steer_[0],
                            .yaw_rate_radps = -rb.getAngularVelocity().dot(up_axis)}, dt_s);
  } else {
    esc_.reset();
  }
  const double throttle = in.throttle * tc_.update(car.sim.assists, max_driven, dt_s) * esc.throttle_factor;

  const double pedal = std::max(static_cast<double>(in.brake), hold_brake ? 1.0 : 0.0);
  std::array<double, 4> cx{}, cy{}, grip{}, stiff_x{}, stiff_y{}, onset{};
  std::array<TireAtLoad, 4> at_load{};  // The load holds for the tick's substeps.
  std::array<TireSettings, 4> off_road{};  // The tires of the wheels off the asphalt.
  std::array<const TireSettings*, 4> tires{};  // Each wheel's tire on the surface under it.
  for (std::size_t i = 0; i < 4; ++i) {
    const bool front = i < 2;
    const double bias = front ? car.brakes.front_bias : 1.0 - car.brakes.front_bias;
    double brake = 0.5 * pedal * bias * car.brakes.max_torque_Nm * abs[i];
    if (in.handbrake && !front) brake += 0.5 * car.brakes.handbrake_torque_Nm;
    brake += esc.brake_Nm[i];
    const Contact& c = contact_[i];
    const double radius = placement_[i].radius_m;
    // Off the road the tire's friction is the surface's share of its own (tire_on_surface.h), and
    // the ground's deformation adds its rolling resistance to the tire's (surface.h). On asphalt
    // the axle's own tire and +0: the same figures, bit for bit.
    const SurfaceSettings& ground = surfaceSettings(c.surface);
    const TireSettings& axle_tire = axleTire(car, front);
    if (c.surface == Surface::Asphalt) {
      tires[i] = &axle_tire;
    } else {
      off_road[i] = tireOnSurface(axle_tire, ground);
      tires[i] = &off_road[i];
    }
    const TireSettings& tire = *tires[i];
    spin_[i].friction_torque_Nm =
        brake + (axle_tire.rolling_resistance_coefficient + ground.added_rolling_resistance) * c.load_N * radius;
    if (c.load_N > 0) {
      // Critical-ish damping of the tire's low-speed spring k = C/σ on the wheel's share of mass.
      const double mass = c.load_N / units::kGravity;
      const double fade = std::clamp(1.0 - std::fabs(c.vx) / kLowSpeedDampingFadeMps, 0.0, 1.0);
      at_load[i] = tireAtLoad(tire, c.load_N);
      stiff_x[i] = at_load[i].longitudinal_stiffness_N;
      stiff_y[i] = at_load[i].cornering_stiffness_N_per_rad;
      onset[i] = slidingOnset(tire, c.load_N);
      const double kx = stiff_x[i] / tire.longitudinal_relaxation_m;
      const double ky = stiff_y[i] / tire.lateral_relaxation_m;
      cx[i] = 2 * kLowSpeedDampingRatio * std::sqrt(kx * mass) * fade;
      cy[i] = 2 * kLowSpeedDampingRatio * std::sqrt(ky * mass) * fade;
      grip[i] = peakMu(tire, c.load_N) * c.load_N;
    }
  }

  DrivelineCommand cmd;
  const bool shifting = gearbox_.shifting();
  const int gear = gearbox_.gear();
  cmd.throttle = throttle;
  cmd.ratio = shifting ? 0.0 : Gearbox::overallRatio(car.gearbox, gear);
  cmd.rev_match = shifting && gearbox_.targetGear() != 0;
  cmd.rev_match_omega =
      std::clamp(Gearbox::roadRpm(car.gearbox, gearbox_.targetGear(), Driveline::driveSpeed(car, spin_)),
                 car.engine.idle_rpm, car.engine.limiter_rpm) *
      units::kRpmToRadPerS;
  cmd.engagement = clutch_.update(car.clutch, car.engine, gear != 0 && !shifting,
                                  driveline_.engine().rpm(), in.throttle,
                                  driveline_.clutchLocked(), in.clutch, dt_s);

  std::array<double, 4> fx_sum{}, fy_sum{}, sliding{};
  for (int step = 0; step < substeps; ++step) {
    for (std::size_t i = 0; i < 4; ++i) {
      const Contact& c = contact_[i];
      const double radius = placement_[i].radius_m;
      if (c.load_N <= 0) {
        slip_[i].reset();
        spin_[i].road_torque_Nm = 0;
        continue;
      }
      const TireSettings& tire = *tires[i];
      const double surface = spin_[i].omega_radps * radius;
      slip_[i].update(surface, c.vx, c.vy, tire.longitudinal_relaxation_m,
                      tire.lateral_relaxation_m, h);
      slip_[i].limitTo(stiff_x[i], stiff_y[i], kSlipLimitOverOnset * onset[i]);
      const TireForce f = brushForce(tire, at_load[i], slip_[i].kappa(), slip_[i].tanAlpha());
      double fx = f.fx_N - cx[i] * (c.vx - surface);
      double fy = f.fy_N - cy[i] * c.vy;
      const double magnitude = withinBound(fx, fy, grip[i]) ? 0.0 : std::hypot(fx, fy);
      if (magnitude > grip[i]) {
        fx *= grip[i] / magnitude;
        fy *= grip[i] / magnitude;
      }
      spin_[i].road_torque_Nm = fx * radius;
      fx_sum[i] += fx;
      fy_sum[i] += fy;
      sliding[i] += f.sliding;
    }
    driveline_.substep(car, cmd, spin_, h);
  }

  btRigidBody& body = body_.body();
  const btVector3 com = body.getWorldTransform().getOrigin();
  drive_force_N_ = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Contact& c = contact_[i];
    sliding_[i] = sliding[i] / substeps;
    if (c.load_N <= 0) continue;
    const double fx = fx_sum[i] / substeps;
    const double fy = fy_sum[i] / substeps;
    drive_force_N_ += fx;
    const btVector3 force = toBt(c.forward) * static_cast<btScalar>(fx) +
                            toBt(c.right) * static_cast<btScalar>(fy) +
                            toBt(c.normal) * static_cast<btScalar>(c.load_N);
    body.applyForce(force, toBt(c.point) - com);
  }
}

void SimVehicle::applyAero() {
  btRigidBody& body = body_.body();
  const btVector3 v = body.getLinearVelocity();
  const double speed = v.length();
  if (speed < 1e-3) return;
  body.applyCentralForce(-v / static_cast<btScalar>(speed) *
                         static_cast<btScalar>(dragForceN(settings_.aero, speed)));
  const btMatrix3x3& basis = body.getWorldTransform().getBasis();
  const btVector3 up = basis.getColumn(2);
  const btVector3 forward = basis.getColumn(1);
  const double down = downforceN(settings_.aero, speed);
  const double front = settings_.sim.downforce_front_fraction;
  // At the axles, so that each axle's tires carry their share.
  body.applyForce(-up * static_cast<btScalar>(down * front),
                  forward * static_cast<btScalar>(settings_.chassis.cgToFrontAxleM()));
  body.applyForce(-up * static_cast<btScalar>(down * (1 - front)),
                  -forward * static_cast<btScalar>(settings_.chassis.cgToRearAxleM()));
}

void SimVehicle::beforeStep(const DriverInput& raw, double dt_s) {
  const DriverInput in = sanitized(raw);
  state_.brake_input = in.brake;  // For the stop lights only: the physics reads `in`.
  const double steer = in.steer * settings_.steering.max_angle_rad;
  steer_ = {steer, steer, 0.0, 0.0};

  castWheels();
  computeLoads();

  const btRigidBody& body = body_.body();
  const double forward_speed =
      body.getLinearVelocity().dot(body.getWorldTransform().getBasis().getColumn(1));
  const GearboxOutput gear_out =
      gearbox_.update(settings_.gearbox,
                      {.request = in.gear,
                       .wheel_speed_radps = Driveline::driveSpeed(settings_, spin_),
                       .forward_speed_mps = forward_speed,
                       .limiter_rpm = settings_.engine.limiter_rpm,
                       .throttle = in.throttle},
                      dt_s);
  // The body's velocity is as it was when forward_speed was read: nothing since moved it.
  integrateWheels(in, gear_out.hold_brake, forward_speed, dt_s);
  applyAero();
}

void SimVehicle::afterStep(double dt_s) {
  const btRigidBody& body = body_.body();
  bool bad = !bodyIsFinite(body);
  for (const WheelSpin& w : spin_) bad = bad || !std::isfinite(w.omega_radps);
  if (bad) {
    // Caught at the tick it appears: the car goes back to its spawn point, the event is counted.
    ++nan_resets_;
    resetTo(spawn_);
    return;
  }
  for (std::size_t i = 0; i < 4; ++i) spin_angle_[i] += spin_[i].omega_radps * dt_s;
  accel_.update(body, dt_s);
  refreshState();
}

void SimVehicle::refreshState() {
  const btTransform& t = body_.body().getWorldTransform();
  VehicleState& s = state_;
  readBodyMotion(body_.body(), s);
  s.lateral_accel_g = accel_.lateralG();
  s.longitudinal_accel_g = accel_.longitudinalG();
  s.engine_rpm = driveline_.engine().rpm();
  s.gear = gearbox_.gear();
  s.target_gear = gearbox_.targetGear();
  s.shifting = gearbox_.shifting();
  s.drive_force_N = drive_force_N_;
  s.nan_resets = nan_resets_;
  s.abs_active = abs_.active();
  s.tc_active = tc_.active();
  s.esc_active = esc_.active();
  s.clutch_locked = driveline_.clutchLocked();
  s.wheels_in_contact = 0;
  const btVector3 up = t.getBasis().getColumn(2);
  for (std::size_t i = 0; i < 4; ++i) {
    const Contact& c = contact_[i];
    const SimWheelPlacement& place = placement_[i];
    WheelState& w = s.wheels[i];
    w.in_contact = c.load_N > 0;
    w.visual_radius_m = place.radius_m;
    w.suspension_length_m = axleSuspension(settings_, place.front).rest_length_m - c.compression_m;
    w.load_N = c.load_N;
    w.steer_rad = steer_[i];
    w.spin_rad = spin_angle_[i];
    w.omega_radps = spin_[i].omega_radps;
    w.slip_ratio = slip_[i].kappa();
    w.slip_angle_rad = std::atan(slip_[i].tanAlpha());
    w.sliding = sliding_[i] >= 1.0;
    const btVector3 hub =
        c.hit ? toBt(c.point) + toBt(c.normal) * static_cast<btScalar>(place.radius_m)
              : t * toBt(place.mount) - up * static_cast<btScalar>(
                                              axleSuspension(settings_, place.front).rest_length_m);
    w.visual_centre = toVec3(hub);
    if (w.in_contact) ++s.wheels_in_contact;
  }
}

void SimVehicle::hash(StateHash& h) const {
  hashBody(body_.body(), h);
  for (std::size_t i = 0; i < 4; ++i) {
    h.add(spin_[i].omega_radps);
    h.add(spin_angle_[i]);
    slip_[i].hash(h);
  }
  driveline_.hash(h);
  gearbox_.hash(h);
  abs_.hash(h);
  tc_.hash(h);
  // Only where it is on, so that a car without it hashes as it did before ESC existed.
  if (settings_.sim.assists.stability_control) esc_.hash(h);
  h.add(clutch_.engagement());
  accel_.hash(h);
  h.add(nan_resets_);
}

void SimVehicle::setSettings(const CarSettings& settings) {
  // Mass, dimensions and mounts belong to the body (a new car changes them); the rest, wheel
  // inertias included, applies from the next tick.
  settings_ = settings;
  for (std::size_t i = 0; i < 4; ++i) {
    spin_[i].inertia_kg_m2 = axleWheel(settings_, i < 2).inertia_kg_m2;
  }
}

void SimVehicle::resetTo(const Pose& pose) {
  body_.placeAt(pose);
  driveline_.reset(settings_);
  gearbox_.reset(settings_.gearbox);
  clutch_.reset();
  abs_.reset();
  tc_.reset();
  esc_.reset();
  for (std::size_t i = 0; i < 4; ++i) {
    spin_[i].omega_radps = 0;
    slip_[i].reset();
    contact_[i] = {};
    spin_angle_[i] = 0;
    sliding_[i] = 0;
    steer_[i] = 0;
  }
  accel_.reset();
  drive_force_N_ = 0;
  refreshState();
}

void SimVehicle::setForwardSpeed(double speed_mps) {
  btRigidBody& body = body_.body();
  const btVector3 v = body.getWorldTransform().getBasis().getColumn(1) * static_cast<btScalar>(speed_mps);
  body.setLinearVelocity(v);
  body.setAngularVelocity(btVector3(0, 0, 0));
  for (std::size_t i = 0; i < 4; ++i) {
    spin_[i].omega_radps = speed_mps / placement_[i].radius_m;
    slip_[i].reset();
  }
  // A car set rolling is in the gear that suits its speed: an automatic's choice, or a manual's
  // left in neutral (as on the grid) put in it, as a driver would be after a formation lap (the
  // AI's manual box on a rolling start: 1st at 108 km/h would over-rev, and Up from neutral
  // takes only 1st).
  const bool manual_rolling = settings_.gearbox.mode == ShiftMode::Manual && gearbox_.gear() == 0 && speed_mps > 1;
  if ((settings_.gearbox.mode == ShiftMode::Automatic && gearbox_.gear() >= 1) || manual_rolling) {
    gearbox_.engage(Gearbox::gearForSpeed(settings_.gearbox, Driveline::driveSpeed(settings_, spin_)));
  }
  const double rpm = Gearbox::roadRpm(settings_.gearbox, gearbox_.gear(),
                                      Driveline::driveSpeed(settings_, spin_));
  driveline_.setEngineRpm(settings_, rpm);
  if (gearbox_.gear() != 0) clutch_.engageFully();
  accel_.reset(toVec3(v));
  refreshState();
}

CarStateSnapshot SimVehicle::saveState() const {
  CarStateSnapshot out{saveBody(body_.body()),
                       SimCarInternals{driveline_, gearbox_, clutch_, abs_, tc_, esc_, spin_, slip_, contact_, spin_angle_,
                                       steer_, sliding_, accel_, drive_force_N_, nan_resets_, state_}};
  return out;
}

bool SimVehicle::restoreState(const CarStateSnapshot& snapshot) {
  if (!snapshot.sim) return false;
  restoreBody(body_.body(), snapshot.body);
  const SimCarInternals& m = *snapshot.sim;
  driveline_ = m.driveline;
  gearbox_ = m.gearbox;
  clutch_ = m.clutch;
  abs_ = m.abs;
  tc_ = m.tc;
  esc_ = m.esc;
  spin_ = m.spin;
  // Wheel inertias are the settings' (setSettings), not the snapshot's: a snapshot restores
  // a state, never a car.
  for (std::size_t i = 0; i < 4; ++i) spin_[i].inertia_kg_m2 = axleWheel(settings_, i < 2).inertia_kg_m2;
  slip_ = m.slip;
  contact_ = m.contact;
  spin_angle_ = m.spin_angle;
  steer_ = m.steer;
  sliding_ = m.sliding;
  accel_ = m.accel;
  drive_force_N_ = m.drive_force_N;
  nan_resets_ = m.nan_resets;
  state_ = m.state;
  return true;
}

}  // namespace redline
