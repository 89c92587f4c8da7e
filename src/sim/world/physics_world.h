#pragma once
// The Bullet dynamics world and the static geometry in it. Stepped once per tick with the
// tick's fixed dt and no internal substeps, so Bullet never sees wall-clock time.

#include <memory>
#include <utility>
#include <vector>

class btBroadphaseInterface;
class btCollisionObject;
class btCollisionDispatcher;
class btCollisionShape;
class btDefaultCollisionConfiguration;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;
class btTransform;
class btTriangleIndexVertexArray;

namespace redline {

struct TriangleMesh;
struct Heightfield;

class PhysicsWorld {
 public:
  PhysicsWorld();
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  [[nodiscard]] btDiscreteDynamicsWorld& dynamics() { return *world_; }

  /// Adds a static body that the world owns, with Coulomb friction `friction` (-).
  btRigidBody& addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& where,
                         double friction);

  /// Adds a static triangle mesh (btBvhTriangleMeshShape), copying its data.
  btRigidBody& addStaticMesh(const TriangleMesh& mesh, double friction);

  /// Adds a static terrain (btHeightfieldTerrainShape), copying its heights.
  btRigidBody& addHeightfield(const Heightfield& terrain, double friction);

  /// Bodies touching a static body whose contact normal is within 45° of horizontal: a wall hit.
  [[nodiscard]] bool touchesWall(const btRigidBody& body, const btRigidBody& wall_body) const;

  /// Every pair of bodies in touch this tick (a contact point within 1 cm), each pair once.
  [[nodiscard]] std::vector<std::pair<const btCollisionObject*, const btCollisionObject*>>
  touchingPairs() const;

  /// One tick: Bullet's stepSimulation(dt, 0) integrates exactly `dt_s` once.
  void step(double dt_s);

 private:
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes_;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies_;
  struct MeshData;
  std::vector<std::unique_ptr<MeshData>> meshes_;
};

}  // namespace redline
