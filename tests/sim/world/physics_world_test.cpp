#include "sim/world/physics_world.h"

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "sim/track/track.h"
#include "sim/world/region_cached_mesh_shape.h"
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

namespace redline {
namespace {

// What a triangle callback was handed, in order.
struct RecordTriangles final : btTriangleCallback {
  void processTriangle(btVector3* triangle, int part, int index) override {
    seen.push_back({index, part, triangle[0], triangle[1], triangle[2]});
  }
  struct Seen {
    int index, part;
    btVector3 a, b, c;
    bool operator==(const Seen& o) const {
      return index == o.index && part == o.part && a == o.a && b == o.b && c == o.c;
    }
  };
  std::vector<Seen> seen;
};

}  // namespace

// The region cache hands a box query the BVH walk's own triangles, in its order: boxes the size
// of a car's, moving along the lap a few centimetres at a time, and now and then jumping.
TEST(RegionCachedMeshShape, HandsOverWhatTheBvhWalkHandsOver) {
  const Track& track = test::shortLoop();
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  for (const Vec3& v : track.collision.vertices) {
    vertices.insert(vertices.end(), {static_cast<btScalar>(v.x), static_cast<btScalar>(v.y), static_cast<btScalar>(v.z)});
  }
  for (const auto& t : track.collision.triangles) {
    for (std::uint32_t i : t) indices.push_back(static_cast<int>(i));
  }
  btTriangleIndexVertexArray array(static_cast<int>(track.collision.triangles.size()), indices.data(),
                                   3 * static_cast<int>(sizeof(int)), static_cast<int>(track.collision.vertices.size()),
                                   vertices.data(), 3 * static_cast<int>(sizeof(btScalar)));
  const RegionCachedMeshShape shape(&array, vertices, indices);
  const Centerline& line = track.centerline;
  int queries = 0, nonempty = 0;
  for (int i = 0; i < 3 * line.size(); ++i) {
    const CenterlinePoint& p = line[(i * 7) % line.size()];  // Jumps, then comes back.
    for (double left : {-4.0, 0.0, 3.5}) {
      const btVector3 centre(static_cast<btScalar>(p.position.x + left * p.left.x),
                             static_cast<btScalar>(p.position.y + left * p.left.y),
                             static_cast<btScalar>(p.position.z + 0.6));
      const btVector3 half(2.6f, 2.6f, 0.8f);
      RecordTriangles ours, bullets;
      shape.processAllTriangles(&ours, centre - half, centre + half);
      shape.btBvhTriangleMeshShape::processAllTriangles(&bullets, centre - half, centre + half);
      ASSERT_EQ(ours.seen.size(), bullets.seen.size()) << i;
      ASSERT_TRUE(ours.seen == bullets.seen) << i;
      ++queries;
      nonempty += bullets.seen.empty() ? 0 : 1;
    }
  }
  EXPECT_GT(nonempty, queries / 2);
}

}  // namespace redline
