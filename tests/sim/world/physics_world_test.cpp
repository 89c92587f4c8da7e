#include "sim/world/physics_world.h"

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <memory>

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
