#pragma once
// The Bullet dynamics world and the static geometry in it. Stepped once per tick with the
// tick's fixed dt and no internal substeps, so Bullet never sees wall-clock time.

#include <LinearMath/btVector3.h>

#include <memory>
#include <utility>
#include <vector>

#include "sim/world/nearby_triangles.h"
#include "sim/world/surface.h"

class btBroadphaseInterface;
class btBvhTriangleMeshShape;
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

/// The closest hit of a ray (btCollisionWorld::ClosestRayResultCallback's fields).
struct RayHit {
  bool hit = false;
  btScalar fraction = 1;  ///< Along the ray, 0 at its start (-).
  btVector3 point{0, 0, 0};
  btVector3 normal{0, 0, 0};  ///< As Bullet reports it: not normalised.
  /// The tag of the static mesh triangle hit (TriangleMesh::surfaces); asphalt for anything else.
  Surface surface = Surface::Asphalt;
};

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

  /// Adds a static triangle mesh (a btBvhTriangleMeshShape that caches its box queries:
  /// region_cached_mesh_shape.h), copying its data, its edges split to kMaxContactEdgeM
  /// (long_edge_split.h: Bullet's contacts with longer triangles come out wrong).
  btRigidBody& addStaticMesh(const TriangleMesh& mesh, double friction);

  /// Adds a static terrain (btHeightfieldTerrainShape), copying its heights.
  btRigidBody& addHeightfield(const Heightfield& terrain, double friction);

  /// Bodies touching a static body whose contact normal is within 45° of horizontal: a wall hit.
  [[nodiscard]] bool touchesWall(const btRigidBody& body, const btRigidBody& wall_body) const;

  /// Every pair of bodies in touch this tick (a contact point within 1 cm), each pair once.
  [[nodiscard]] std::vector<std::pair<const btCollisionObject*, const btCollisionObject*>>
  touchingPairs() const;

  /// Makes `near` hold the static meshes' triangles around the box `low`..`high` (the rays a car
  /// is about to cast), unless it already covers that box, and notes whether any body but
  /// `ignore` (the car) and the meshes comes near that box this tick.
  void gatherNearby(const btVector3& low, const btVector3& high, const btCollisionObject* ignore,
                    NearbyTriangles& near) const;

  /// The closest hit of the ray `from`..`to` on anything but `ignore` (the car gatherNearby was
  /// told of): the hit that dynamics().rayTest with a ClosestRayResultCallback gives, bit for
  /// bit, but with the static meshes' triangles taken from `near` (which must cover the ray:
  /// gatherNearby) rather than from a walk of their BVHs. The other bodies (cars, terrain) go
  /// through the broadphase as before, and first; the meshes follow, as the broadphase's fixed
  /// set followed its moving one.
  [[nodiscard]] RayHit rayTest(const btVector3& from, const btVector3& to,
                               const btCollisionObject* ignore, const NearbyTriangles& near) const;

  /// One tick: Bullet's stepSimulation(dt, 0) integrates exactly `dt_s` once.
  void step(double dt_s);

 private:
  /// Whether any body but `ignore` and the meshes has a broadphase volume within a centimetre
  /// of the box `low`..`high`.
  [[nodiscard]] bool anotherBodyNear(const btVector3& low, const btVector3& high,
                                     const btCollisionObject* ignore) const;

  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes_;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies_;
  struct MeshData;
  std::vector<std::unique_ptr<MeshData>> meshes_;
  /// The static triangle meshes, for rayTest's lists of nearby triangles.
  struct RayMesh {
    btRigidBody* body;  // Not const: Bullet's filter test takes its proxy so.
    btBvhTriangleMeshShape* shape;
    const MeshData* data;
  };
  std::vector<RayMesh> ray_meshes_;
};

}  // namespace redline
