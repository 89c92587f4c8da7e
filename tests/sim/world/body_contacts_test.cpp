// The body contact report (sim/world/body_contacts.h, VehicleState::body_contact): a sim-model
// car driven along a wall and steered into it scrapes it; the report puts the point on the wall,
// the normal out of it and the sliding speed at the car's speed along it.

#include "sim/world/body_contacts.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/scenarios/proving_ground_rig.h"
#include "sim/world/physics_world.h"
#include "sim/world/triangle_mesh.h"
#include "test_car.h"

namespace redline {
namespace {

constexpr double kWallX = 2.2;  // The wall's face (m): the car starts on x = 0 heading about +y.

TEST(BodyContacts, ACarScrapingAWallReportsThePointOnTheWallAndItsSlidingSpeed) {
  // Parallel to the wall, 0.15 m of gap from its side, steered to drift in at a quarter of a
  // degree: the side meets the wall along its length, as in a scrape, not the front corner first
  // (which the wall's friction turns further in and spins off).
  ProvingGroundRig rig(test::shippedR8(), ScenarioOptions{.model = VehicleModel::Sim},
                       Pose{{kWallX - 0.5 * test::shippedR8().chassis.body_width_m - 0.15, 0, 0}, 0, 0});
  // A concrete wall 1.5 m high along +y, its face at x = kWallX, as the tracks' walls are: a
  // triangle mesh, here one 1200 m panel. PhysicsWorld splits it (long_edge_split.h); whole,
  // Bullet's contact normals with it came out tens of degrees wrong and stopped the car dead.
  TriangleMesh wall;
  wall.vertices = {{kWallX, -100, 0}, {kWallX, 1100, 0}, {kWallX, 1100, 1.5}, {kWallX, -100, 1.5}};
  wall.triangles = {{0, 2, 1}, {0, 3, 2}};  // Counter-clockwise seen from the road (-x).
  rig.simulation().world().addStaticMesh(wall, 0.5);
  rig.settle();
  rig.simulation().vehicle(0).setForwardSpeed(25.0);
  rig.step(DriverInput{});
  // On its wheels on open road, the body touches nothing.
  EXPECT_FALSE(rig.state().body_contact.touching);
  int touching = 0, pushed = 0;
  double first_touch_mps = 0;
  double worst_point_m = 0, worst_normal = 0, worst_speed_share = 0, impulse_Ns = 0;
  for (int tick = 0; tick < 3 * 240; ++tick) {
    // Steered to hold its course a quarter of a degree into the wall (x right, y ahead; positive
    // lock turns right, towards the wall), so that it keeps scraping.
    const VehicleState& before = rig.state();
    const double course_rad = std::atan2(before.velocity.x, before.velocity.y);
    DriverInput in;
    in.throttle = 0.4f;
    in.steer = static_cast<float>(std::clamp(2.0 * (0.25 * M_PI / 180 - course_rad), -0.05, 0.05));
    rig.step(in);
    const VehicleState& s = rig.state();
    const BodyContact& c = s.body_contact;
    if (!c.touching) continue;
    if (touching++ == 0) first_touch_mps = s.velocity.y;
    // Brushing it within the contacts' margin pushes on some ticks and not on others.
    if (c.normal_impulse_Ns <= 0) continue;
    ++pushed;
    impulse_Ns += c.normal_impulse_Ns;
    worst_point_m = std::max(worst_point_m, std::abs(c.point.x - kWallX));
    worst_normal = std::max(worst_normal, std::abs(c.normal.x + 1));
    // The car's speed along the wall, at its centre of mass: the scrape's sliding speed within
    // what its yaw rate adds at the contact, ω·r with r about the half length (2.2 m).
    const double along_mps = std::abs(s.velocity.y);
    const double allowance = 0.05 * along_mps + std::abs(s.yaw_rate_radps) * 2.3;
    worst_speed_share = std::max(worst_speed_share, std::abs(c.sliding_speed_mps - along_mps) / allowance);
    EXPECT_NEAR(c.normal_force_N, c.normal_impulse_Ns / rig.dt(), 1e-6 * c.normal_force_N);
  }
  EXPECT_GT(touching, 240);  // At least a second along the wall,
  EXPECT_GT(pushed, 24);     // pushed off it for a tenth of that,
  // and sliding along it: no snag. Bullet's contacts with a wall triangle 1200 m long stopped the
  // car from 26.6 m/s within 36 ticks (long_edge_split.h).
  EXPECT_GT(rig.state().velocity.y, 0.95 * first_touch_mps);
  EXPECT_LT(worst_point_m, 0.02);
  EXPECT_LT(worst_normal, 0.02);
  EXPECT_LE(worst_speed_share, 1.0);
  EXPECT_GT(impulse_Ns, 0);
}

}  // namespace
}  // namespace redline

