#include "sim/world/physics_world.h"

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <memory>

#include "sim/track/track.h"
#include "test_track.h"

namespace redline {
namespace {

// Two 1 m boxes on the ground, their centres `apart_m` apart along x, settled for half a second.
struct TwoBoxes {
  explicit TwoBoxes(double apart_m) {
    world.addStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btTransform::getIdentity(), 0.9);
    for (int i = 0; i < 2; ++i) {
      btTransform at = btTransform::getIdentity();
      at.setOrigin(btVector3(static_cast<btScalar>(i * apart_m), 0, 0.5f));
      motion[i] = std::make_unique<btDefaultMotionState>(at);
      btVector3 inertia;
      shape.calculateLocalInertia(1, inertia);
      body[i] = std::make_unique<btRigidBody>(1, motion[i].get(), &shape, inertia);
      world.dynamics().addRigidBody(body[i].get());
    }
    for (int t = 0; t < 120; ++t) world.step(1.0 / 240);
  }
  ~TwoBoxes() {
    for (auto& b : body) world.dynamics().removeRigidBody(b.get());
  }
  bool touching() const {
    for (const auto& [a, b] : world.touchingPairs()) {
      if ((a == body[0].get() && b == body[1].get()) || (a == body[1].get() && b == body[0].get())) return true;
    }
    return false;
  }

  PhysicsWorld world;
  btBoxShape shape{btVector3(0.5f, 0.5f, 0.5f)};
  std::unique_ptr<btDefaultMotionState> motion[2];
  std::unique_ptr<btRigidBody> body[2];
};

// The race counts car-to-car contacts from these pairs (issue 3: "it avoids the others").
TEST(PhysicsWorld, TouchingPairsHoldsTwoBodiesInContact) {
  EXPECT_TRUE(TwoBoxes(1.0).touching());
}

TEST(PhysicsWorld, TouchingPairsLeavesOutBodiesApart) {
  EXPECT_FALSE(TwoBoxes(1.5).touching());
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

// A ray the way Bullet's world casts it, for comparison.
RayHit bulletRay(PhysicsWorld& world, const btVector3& from, const btVector3& to) {
  btCollisionWorld::ClosestRayResultCallback ray(from, to);
  world.dynamics().rayTest(from, to, ray);
  return {ray.hasHit(), ray.m_closestHitFraction, ray.m_hitPointWorld, ray.m_hitNormalWorld};
}

}  // namespace

// The nearby-triangle rays give Bullet's own hits bit for bit: over the whole test loop, rays
// down onto the road at many offsets (the quads' diagonals and the edges included) and
// sideways into the walls, moving on by a few centimetres at a time as a car does.
TEST(PhysicsWorld, NearbyTriangleRaysHitWhatBulletsRaysHit) {
  const Track& track = test::shortLoop();
  PhysicsWorld world;
  addTrackToWorld(world, track);
  NearbyTriangles near;
  const Centerline& line = track.centerline;
  int compared = 0, hits = 0;
  for (int i = 0; i < line.size(); ++i) {
    const CenterlinePoint& p = line[i];
    const CenterlinePoint& q = line[i + 1];
    for (double f = 0; f < 1; f += 0.13) {
      for (double left = -p.half_width_m - 1; left <= p.half_width_m + 1; left += 0.37) {
        const double x = p.position.x + f * (q.position.x - p.position.x) + left * p.left.x;
        const double y = p.position.y + f * (q.position.y - p.position.y) + left * p.left.y;
        const double z = p.position.z + f * (q.position.z - p.position.z);
        const btVector3 down_from(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z + 0.6));
        const btVector3 down_to(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z - 0.2));
        const btVector3 side_to = down_from + btVector3(static_cast<btScalar>(3 * p.left.x), static_cast<btScalar>(3 * p.left.y), -0.3f);
        for (const btVector3& to : {down_to, side_to}) {
          btVector3 low = down_from, high = down_from;
          low.setMin(to);
          high.setMax(to);
          world.gatherNearby(low, high, nullptr, near);
          const RayHit ours = world.rayTest(down_from, to, nullptr, near);
          const RayHit bullets = bulletRay(world, down_from, to);
          ASSERT_EQ(ours.hit, bullets.hit) << i << ' ' << f << ' ' << left;
          ++compared;
          if (!ours.hit) continue;
          ++hits;
          ASSERT_EQ(ours.fraction, bullets.fraction) << i << ' ' << f << ' ' << left;
          for (int k = 0; k < 3; ++k) {
            ASSERT_EQ(ours.point[k], bullets.point[k]) << i << ' ' << f << ' ' << left;
            ASSERT_EQ(ours.normal[k], bullets.normal[k]) << i << ' ' << f << ' ' << left;
          }
        }
      }
    }
  }
  EXPECT_GT(hits, compared / 2);
}

}  // namespace redline
