// The sim (wheel-driven) model as a whole: holding still, braking, traction, stability.

#include "sim/vehicle/sim_vehicle.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sim/drivers/path_steering.h"
#include "sim/gearbox/gearbox.h"
#include "sim/scenarios/proving_ground_rig.h"
#include "sim/scenarios/skidpad.h"
#include "sim/world/physics_world.h"
#include "sim/drive_helpers.h"
#include "test_car.h"

namespace redline {
namespace {

using test::accelerateTo;
using test::runFor;

const ScenarioOptions kSim{.model = VehicleModel::Sim};

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

}  // namespace

TEST(SimVehicle, AParkedCarStaysPutWithoutJitter) {
  ProvingGroundRig rig(test::shippedR8(), kSim);
  rig.settle(2.0);
  const Vec3 p0 = rig.state().position;
  const double max_vz = test::maxVerticalSpeedParked(rig, 5.0);
  EXPECT_LT(distance(rig.state().position, p0), 0.005);
  EXPECT_LT(max_vz, 0.005);
  EXPECT_EQ(rig.state().wheels_in_contact, 4);
}

TEST(SimVehicle, TheHandbrakeHoldsTheCarStillOnATwentyPercentSlope) {
  ProvingGroundRig rig(test::shippedR8(), kSim);
  // A 20% grade rising towards +y: gravity tilted by atan(0.2) about x.
  const double grade = std::atan(0.2);
  rig.simulation().world().dynamics().setGravity(
      btVector3(0, static_cast<btScalar>(-units::kGravity * std::sin(grade)),
                static_cast<btScalar>(-units::kGravity * std::cos(grade))));
  DriverInput parked;
  parked.handbrake = true;
  runFor(rig, 2.0, parked);
  const Vec3 p0 = rig.state().position;
  runFor(rig, 10.0, parked);
  EXPECT_LT(distance(rig.state().position, p0), 0.01);
  EXPECT_LT(groundSpeedMps(rig.state()), 0.01);
}

TEST(SimVehicle, AbsKeepsTheWheelsShortOfLock) {
  auto min_wheel_speed_ratio = [](bool abs) {
    CarSettings car = test::shippedR8();
    car.sim.assists.abs = abs;
    ProvingGroundRig rig(car, kSim);
    rig.settle();
    accelerateTo(rig, 100 * units::kKmhToMps);
    DriverInput stop;
    stop.brake = 1;
    double lowest = 1;
    while (rig.state().forward_speed_mps > 3 && rig.time() < 60) {
      rig.step(stop);
      for (const WheelState& w : rig.state().wheels) {
        lowest = std::min(lowest, w.omega_radps * w.visual_radius_m / rig.state().forward_speed_mps);
      }
    }
    return lowest;
  };
  EXPECT_GT(min_wheel_speed_ratio(true), 0.5);   // ABS: never below half of road speed.
  EXPECT_LT(min_wheel_speed_ratio(false), 0.05); // Without: the wheels lock.
}

TEST(SimVehicle, TractionControlLimitsWheelspin) {
  auto max_slip = [](bool tc) {
    CarSettings car = test::shippedR8();
    car.sim.assists.traction_control = tc;
    ProvingGroundRig rig(car, kSim);
    rig.settle();
    DriverInput launch;
    launch.throttle = 1;
    double most = 0;
    for (int i = 0; i < 240 * 2; ++i) {
      rig.step(launch);
      if (rig.state().forward_speed_mps < 3) continue;  // Past the first metres.
      for (const WheelState& w : rig.state().wheels) most = std::max(most, w.slip_ratio);
    }
    return most;
  };
  const double with_tc = max_slip(true);
  const double without = max_slip(false);
  EXPECT_LT(with_tc, 0.6 * without);
  EXPECT_LT(with_tc, 0.25);  // Near its 0.15 target.
}

TEST(SimVehicle, EngineBrakingSlowsTheCarInGear) {
  auto speed_lost = [](bool neutral) {
    ProvingGroundRig rig(test::shippedR8(), kSim);
    rig.settle();
    accelerateTo(rig, 25);
    DriverInput lift;
    if (neutral) {
      lift.gear = GearRequest::Neutral;
      rig.step(lift);
      lift.gear = GearRequest::None;
    }
    const double v0 = rig.state().forward_speed_mps;
    runFor(rig, 3.0, lift);
    return v0 - rig.state().forward_speed_mps;
  };
  const double coasting = speed_lost(true);
  const double in_gear = speed_lost(false);
  EXPECT_GT(coasting, 0.5);             // Drag and rolling resistance alone.
  EXPECT_GT(in_gear, coasting + 1.0);   // The engine's friction, through the gears.
}

TEST(SimVehicle, DownforceRaisesCorneringGrip) {
  // A 150 m circle, about 150 km/h at the limit: 0.479 N/(m/s)² of downforce is ~1 kN there.
  CarSettings with = test::shippedR8();
  CarSettings without = with;
  without.aero.downforce_coefficient = 0;
  const double g_with = runSkidpad(with, kSim, 150).lateral_g;
  const double g_without = runSkidpad(without, kSim, 150).lateral_g;
  EXPECT_GT(g_with, g_without + 0.02);
}

TEST(SimVehicle, StableFlatOutAt300KmH) {
  ProvingGroundRig rig(test::shippedR8(), kSim);
  rig.settle();
  rig.simulation().vehicle(0).setForwardSpeed(83.0);
  double max_yaw = 0, max_lateral = 0, min_up = 1;
  int min_contact = 4;
  const Vec3 start = rig.state().position;
  for (int i = 0; i < 240 * 5; ++i) {
    DriverInput in;
    in.throttle = 1;
    in.steer = static_cast<float>(steerAlongLine(rig.state(), start, 0.0));
    rig.step(in);
    if (i < 240) continue;  // Let the engine and gear settle after the set-up.
    const VehicleState& s = rig.state();
    max_yaw = std::max(max_yaw, std::fabs(s.yaw_rate_radps));
    max_lateral = std::max(max_lateral, std::fabs(s.lateral_speed_mps));
    min_up = std::min(min_up, s.up_z);
    min_contact = std::min(min_contact, s.wheels_in_contact);
  }
  EXPECT_LT(max_yaw, 0.02);
  EXPECT_LT(max_lateral, 0.1);
  EXPECT_GT(min_up, 0.999);
  EXPECT_EQ(min_contact, 4);
  EXPECT_GT(rig.state().forward_speed_mps, 80);
}

TEST(SimVehicle, DoesNotTunnelThroughAThinWallAt330KmH) {
  ProvingGroundRig rig(test::shippedR8(), kSim);
  // A single-sided triangle-mesh wall across the road 40 m ahead, as track walls are built.
  auto mesh = std::make_unique<btTriangleMesh>();
  const btScalar y = 40;
  mesh->addTriangle(btVector3(-20, y, 0), btVector3(20, y, 0), btVector3(20, y, 4));
  mesh->addTriangle(btVector3(-20, y, 0), btVector3(20, y, 4), btVector3(-20, y, 4));
  auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  btTransform at;
  at.setIdentity();
  rig.simulation().world().addStatic(std::move(shape), at, 0.5);
  rig.settle();
  rig.simulation().vehicle(0).setForwardSpeed(330 * units::kKmhToMps);
  double furthest = 0;
  for (int i = 0; i < 240; ++i) {
    rig.step(DriverInput{});
    furthest = std::max(furthest, rig.state().position.y);
  }
  EXPECT_LT(furthest, 40.0);
}

TEST(SimVehicle, AFlippedCarCanBeReset) {
  ProvingGroundRig rig(test::shippedR8(), kSim);
  rig.settle();
  auto& car = dynamic_cast<SimVehicle&>(rig.simulation().vehicle(0));
  // Roof down, 2 m up: dropped on its back.
  btTransform upside_down;
  upside_down.setIdentity();
  upside_down.setRotation(btQuaternion(btVector3(0, 1, 0), static_cast<btScalar>(units::kPi)));
  upside_down.setOrigin(btVector3(0, 0, 2));
  car.body().setWorldTransform(upside_down);
  runFor(rig, 3.0, DriverInput{});
  ASSERT_LT(rig.state().up_z, 0.5);  // It really is over.
  car.resetTo(Pose{{0, 0, 0}, 0});
  runFor(rig, 1.0, DriverInput{});
  EXPECT_GT(rig.state().up_z, 0.999);
  EXPECT_EQ(rig.state().wheels_in_contact, 4);
  EXPECT_LT(groundSpeedMps(rig.state()), 0.05);
}

TEST(SimVehicle, NoNonFiniteValueReachesTheState) {
  ProvingGroundRig rig(test::shippedR8(), kSim);
  rig.settle();
  DriverInput wild;
  wild.throttle = std::nanf("");
  wild.steer = 1e30f;
  wild.brake = -5;
  for (int i = 0; i < 240 * 3; ++i) {
    rig.step(wild);
    const VehicleState& s = rig.state();
    ASSERT_TRUE(std::isfinite(s.position.x) && std::isfinite(s.engine_rpm) &&
                std::isfinite(s.wheels[2].omega_radps));
  }
  EXPECT_EQ(rig.state().nan_resets, 0);
}

TEST(SimVehicle, SameInputsSameStateBitForBit) {
  auto run = [] {
    ProvingGroundRig rig(test::shippedR8(), kSim);
    rig.settle();
    for (int i = 0; i < 240 * 8; ++i) {
      DriverInput in;
      in.throttle = i < 240 * 5 ? 1.0f : 0.0f;
      in.brake = i >= 240 * 5 ? 0.7f : 0.0f;
      in.steer = static_cast<float>(0.2 * std::sin(i / 240.0));
      rig.step(in);
    }
    return rig.stateHash();
  };
  EXPECT_EQ(run(), run());
}

}  // namespace redline

namespace redline {

TEST(SimVehicle, RearAndFrontWheelDriveAreSelectable) {
  // Under power only the driven axle's tires slip; the other axle's wheels just roll.
  auto slips = [](DriveLayout layout, double front_fraction) {
    CarSettings car = test::shippedR8();
    car.drivetrain.layout = layout;
    car.drivetrain.front_drive_fraction = front_fraction;
    ProvingGroundRig rig(car, kSim);
    rig.settle();
    DriverInput go;
    go.throttle = 1;
    runFor(rig, 1.5, go);
    const auto& w = rig.state().wheels;
    return std::pair{0.5 * (w[0].slip_ratio + w[1].slip_ratio), 0.5 * (w[2].slip_ratio + w[3].slip_ratio)};
  };
  const auto [rwd_front, rwd_rear] = slips(DriveLayout::RearWheel, 0.0);
  EXPECT_LT(std::fabs(rwd_front), 0.01);
  EXPECT_GT(rwd_rear, 0.03);
  const auto [fwd_front, fwd_rear] = slips(DriveLayout::FrontWheel, 1.0);
  EXPECT_GT(fwd_front, 0.03);
  EXPECT_LT(std::fabs(fwd_rear), 0.01);
}

TEST(SimVehicle, TheManualGearboxShiftsOnRequest) {
  CarSettings car = test::shippedR8();
  car.gearbox.mode = ShiftMode::Manual;
  ProvingGroundRig rig(car, kSim);
  rig.settle();
  EXPECT_EQ(rig.state().gear, 0);  // A manual starts in neutral.
  DriverInput go;
  go.throttle = 1;
  runFor(rig, 1.0, go);
  EXPECT_LT(rig.state().forward_speed_mps, 0.1);  // Neutral: the engine revs, the car stays.
  DriverInput up;
  up.gear = GearRequest::Up;
  rig.step(up);
  runFor(rig, 3.0, go);
  EXPECT_EQ(rig.state().gear, 1);   // No automatic upshift, however high the revs...
  EXPECT_GT(rig.state().engine_rpm, 7500);
  EXPECT_LT(rig.state().engine_rpm, car.engine.limiter_rpm + 100);  // ...the limiter holds it.
  rig.step(up);
  runFor(rig, 1.0, go);
  EXPECT_EQ(rig.state().gear, 2);
}

// A change down made braking with the throttle shut (the automatic's, below 1000 rpm × the
// ratio) leaves the engine rev-matched to the road; the clutch must then close, so that the
// engine goes on turning with the road and brakes the car. Left open (it re-engaged only with
// throttle), the engine idled down while the car braked, and the clutch, closing on the throttle
// at the apex, jerked the car back.
TEST(SimVehicle, AfterAChangeDownWithTheThrottleShutTheEngineTurnsWithTheRoad) {
  const CarSettings& car = test::shippedR8();
  ProvingGroundRig rig(car, kSim);
  rig.settle();
  accelerateTo(rig, 20);
  const int from = rig.state().gear;
  DriverInput brake;
  brake.brake = 0.3f;
  const double give_up = rig.time() + 10;
  while (rig.state().target_gear == from && rig.time() < give_up) rig.step(brake);
  ASSERT_LT(rig.state().target_gear, from);
  runFor(rig, 0.5, DriverInput{});
  const VehicleState& s = rig.state();
  ASSERT_EQ(s.gear, s.target_gear);
  const double road_rpm = Gearbox::roadRpm(car.gearbox, s.gear, s.forward_speed_mps / car.rear_wheel.rolling_radius_m);
  EXPECT_TRUE(s.clutch_locked);
  EXPECT_NEAR(s.engine_rpm, road_rpm, 0.05 * road_rpm);
}

}  // namespace redline
