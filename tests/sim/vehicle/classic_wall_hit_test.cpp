// The classic model driven into the proving ground's banked bowl wall at 220 km/h, 7° off the
// road's heading, wheel straight, on the turn's 10° bank: it must scrape along the wall, not roll
// over (issue 16's rollover soak rolled the classic 12 times in 1000 sequences, each in such a
// hit). The second test runs the same hit on Bullet's bare wheels (no bump stop, μ · load at any
// load: the classic before raycast_tire_vehicle.h), which rolls the car, so the scenario is known
// to be one that can roll it. The third runs the bare wheels with the tires meeting the wall
// (issue 16's tire colliders): the same hit no longer rolls them.

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "core/units.h"
#include "sim/drivers/path_steering.h"
#include "sim/scenarios/rollover_meter.h"
#include "sim/simulation.h"
#include "sim/world/physics_world.h"
#include "test_car.h"

namespace redline {
namespace {

const Track& provingGround() {
  static const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/proving_ground.toml").value()).value();
  return track;
}

struct WallHit {
  bool rolled = false;
  double min_up_z = 1;
  double wall_impulse_N_s = 0;  ///< Sum of the contact impulses with a level normal (a wall).
};

/// `angle_deg` toward the outer wall from the road's heading, at `centerline_index` on the bowl,
/// `offset_m` left of the centre line, held at `speed_kmh` by the pedals, wheel straight, 5 s.
/// `tires`: false takes the wall-only tire colliders (children 1.. of the chassis compound,
/// chassis_body.h) off the body, leaving the box alone, as the classic was before issue 16's fix.
WallHit driveIntoTheWall(const CarSettings& car, int centerline_index, double offset_m,
                         double speed_kmh, double angle_deg, bool tires = true) {
  const Track& track = provingGround();
  Simulation sim;
  addTrackToWorld(sim.world(), track);
  Pose pose = track.roadPose(centerline_index, offset_m);
  pose.heading_rad += angle_deg * units::kPi / 180.0;  // Clockwise: towards the right, outer, wall.
  sim.addVehicle(VehicleModel::Classic, car, pose);
  if (!tires) {
    // The test's own surgery on the body it made (the vehicle gives it out const).
    auto& body = const_cast<btRigidBody&>(sim.vehicle(0).chassisBody());
    auto* compound = static_cast<btCompoundShape*>(body.getCollisionShape());
    while (compound->getNumChildShapes() > 1) compound->removeChildShapeByIndex(compound->getNumChildShapes() - 1);
  }
  DriverInput hold_brake;
  hold_brake.brake = 1;
  for (int i = 0; i < 120; ++i) sim.step(hold_brake);
  const double speed_mps = speed_kmh * units::kKmhToMps;
  sim.vehicle(0).setForwardSpeed(speed_mps);
  SpeedHold hold;
  RolloverMeter meter;
  WallHit hit;
  const btCollisionObject* body = &sim.vehicle(0).chassisBody();
  for (int i = 0; i < 240 * 5; ++i) {
    const SpeedHold::Pedals pedals = hold.update(speed_mps, groundSpeedMps(sim.vehicle(0).state()), sim.clock().dt());
    DriverInput in;
    in.throttle = static_cast<float>(pedals.throttle);
    in.brake = static_cast<float>(pedals.brake);
    sim.step(in);
    meter.update(sim);
    btDispatcher& contacts = *sim.world().dynamics().getDispatcher();
    for (int m = 0; m < contacts.getNumManifolds(); ++m) {
      const btPersistentManifold& manifold = *contacts.getManifoldByIndexInternal(m);
      if (manifold.getBody0() != body && manifold.getBody1() != body) continue;
      for (int k = 0; k < manifold.getNumContacts(); ++k) {
        const btManifoldPoint& point = manifold.getContactPoint(k);
        if (std::fabs(point.m_normalWorldOnB.z()) < 0.3f) hit.wall_impulse_N_s += point.m_appliedImpulse;
      }
    }
  }
  hit.rolled = meter.rolled();
  hit.min_up_z = meter.minUpZ();
  return hit;
}

// On the bowl's bank, a metre right of the centre line, 7° towards the outer wall: the wall meets
// the car's side at about 27 km/h across it, as in the soak's rolls.
constexpr int kBowlIndex = 400;
constexpr double kOffsetM = -1.0;
constexpr double kSpeedKmh = 220.0;
constexpr double kAngleDeg = 7.0;

TEST(ClassicWallHit, BowlWallAt220KmHScrapesWithoutRolling) {
  const WallHit hit = driveIntoTheWall(test::shippedR8(), kBowlIndex, kOffsetM, kSpeedKmh, kAngleDeg);
  EXPECT_GT(hit.wall_impulse_N_s, 5000.0);  // It did hit the wall, hard.
  EXPECT_FALSE(hit.rolled) << "lowest up·z " << hit.min_up_z;
  EXPECT_GT(hit.min_up_z, 0.8);
}

// On Bullet's bare wheels (no bump stop, no load-sensitive tires) and without the tire
// colliders, the body alone meets the wall. The old body, one btBoxShape at full width and height
// out to its corners, rolled the car here (up·z 0.13, measured on 65f53bc); the car's outline
// keeps it upright (0.85). Not a proof that the outline alone did it: a convex hull of the old
// box's size, as an outline of one segment, stayed upright too (0.93), so Bullet's contact points
// for a hull and for a box differ here as well.
TEST(ClassicWallHit, WithBulletsBareWheelsTheCarsOutlineStaysUpright) {
  CarSettings car = test::shippedR8();
  car.classic.suspension.bump_stop_N_per_m = 0;
  car.classic.load_sensitive_tires = false;
  const WallHit hit = driveIntoTheWall(car, kBowlIndex, kOffsetM, kSpeedKmh, kAngleDeg, false);
  EXPECT_GT(hit.wall_impulse_N_s, 5000.0);
  EXPECT_FALSE(hit.rolled) << "lowest up·z " << hit.min_up_z;
}

TEST(ClassicWallHit, WithTheTiresMeetingTheWallEvenBareWheelsStayUpright) {
  CarSettings car = test::shippedR8();
  car.classic.suspension.bump_stop_N_per_m = 0;
  car.classic.load_sensitive_tires = false;
  const WallHit hit = driveIntoTheWall(car, kBowlIndex, kOffsetM, kSpeedKmh, kAngleDeg);
  EXPECT_GT(hit.wall_impulse_N_s, 5000.0);
  EXPECT_FALSE(hit.rolled) << "lowest up·z " << hit.min_up_z;
}

}  // namespace
}  // namespace redline
