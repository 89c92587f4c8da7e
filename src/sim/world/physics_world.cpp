#include "sim/world/physics_world.h"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "core/units.h"
#include "sim/world/heightfield.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

PhysicsWorld::PhysicsWorld()
    : config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), config_.get())) {
  // Z up, as in every Redline frame: x right, y forward, z up.
  world_->setGravity(btVector3(0, 0, static_cast<btScalar>(-units::kGravity)));
}

// Bullet's mesh interface points into arrays it does not own: they live here, with the world.
struct PhysicsWorld::MeshData {
  std::vector<float> heights;
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;
};

PhysicsWorld::~PhysicsWorld() {
  for (auto& body : static_bodies_) world_->removeRigidBody(body.get());
}

btRigidBody& PhysicsWorld::addStatic(std::unique_ptr<btCollisionShape> shape,
                                     const btTransform& where, double friction) {
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
  info.m_startWorldTransform = where;
  info.m_friction = static_cast<btScalar>(friction);
  info.m_restitution = 0;
  auto body = std::make_unique<btRigidBody>(info);
  world_->addRigidBody(body.get());
  static_shapes_.push_back(std::move(shape));
  static_bodies_.push_back(std::move(body));
  return *static_bodies_.back();
}

btRigidBody& PhysicsWorld::addStaticMesh(const TriangleMesh& mesh, double friction) {
  auto data = std::make_unique<MeshData>();
  for (const Vec3& v : mesh.vertices) {
    data->vertices.push_back(static_cast<btScalar>(v.x));
    data->vertices.push_back(static_cast<btScalar>(v.y));
    data->vertices.push_back(static_cast<btScalar>(v.z));
  }
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t i : t) data->indices.push_back(static_cast<int>(i));
  }
  data->array = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(mesh.triangles.size()), data->indices.data(), 3 * static_cast<int>(sizeof(int)),
      static_cast<int>(mesh.vertices.size()), data->vertices.data(),
      3 * static_cast<int>(sizeof(btScalar)));
  auto shape = std::make_unique<btBvhTriangleMeshShape>(data->array.get(), true);
  meshes_.push_back(std::move(data));
  btTransform at;
  at.setIdentity();
  return addStatic(std::move(shape), at, friction);
}

btRigidBody& PhysicsWorld::addHeightfield(const Heightfield& terrain, double friction) {
  auto data = std::make_unique<MeshData>();
  data->heights = terrain.heights_m;
  const double lo = terrain.minHeight(), hi = terrain.maxHeight();
  auto shape = std::make_unique<btHeightfieldTerrainShape>(
      terrain.samples, terrain.samples, data->heights.data(), btScalar(1), static_cast<btScalar>(lo),
      static_cast<btScalar>(hi), 2, PHY_FLOAT, false);
  const auto cell = static_cast<btScalar>(terrain.cell_m);
  shape->setLocalScaling(btVector3(cell, cell, 1));
  meshes_.push_back(std::move(data));
  // Bullet centres the shape on its bounding box: the middle height goes at the origin's height.
  btTransform at;
  at.setIdentity();
  at.setOrigin(btVector3(0, 0, static_cast<btScalar>(0.5 * (lo + hi))));
  return addStatic(std::move(shape), at, friction);
}

bool PhysicsWorld::touchesWall(const btRigidBody& body, const btRigidBody& wall_body) const {
  btDispatcher* dispatcher = world_->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool ours = (manifold->getBody0() == &body && manifold->getBody1() == &wall_body) ||
                      (manifold->getBody1() == &body && manifold->getBody0() == &wall_body);
    if (!ours) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      if (point.getDistance() < 0.01f && std::fabs(point.m_normalWorldOnB.z()) < 0.7071f) return true;
    }
  }
  return false;
}

std::vector<std::pair<const btCollisionObject*, const btCollisionObject*>>
PhysicsWorld::touchingPairs() const {
  std::vector<std::pair<const btCollisionObject*, const btCollisionObject*>> pairs;
  btDispatcher* dispatcher = world_->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      if (manifold->getContactPoint(c).getDistance() < 0.01f) {
        pairs.emplace_back(manifold->getBody0(), manifold->getBody1());
        break;
      }
    }
  }
  return pairs;
}

void PhysicsWorld::step(double dt_s) { world_->stepSimulation(static_cast<btScalar>(dt_s), 0); }

}  // namespace redline
