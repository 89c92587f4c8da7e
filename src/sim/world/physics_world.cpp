#include "sim/world/physics_world.h"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/CollisionShapes/btTriangleInfoMap.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/units.h"
#include "sim/world/bvh_leaves.h"
#include "sim/world/heightfield.h"
#include "sim/world/internal_edges.h"
#include "sim/world/long_edge_split.h"
#include "sim/world/region_cached_mesh_shape.h"
#include "sim/world/triangle_mesh.h"
#include "sim/world/wall_only_contacts.h"

namespace redline {
namespace {

// How far the box of a car's nearby triangles reaches beyond the rays that asked for it (m). At
// 300 km/h a car moves 35 cm a tick, so its list is refreshed about once in four ticks; a larger
// box lists more triangles for every ray to try. 0.75, 1.5 and 3 m timed within the machine's
// noise of each other (BM_WheelRaysNearby); 1.5 m keeps both the refreshes and the lists short.
constexpr btScalar kNearbyMarginM = 1.5;



// Hands a triangle's hit to the ray's result as btCollisionWorld::rayTestSingleInternal's own
// BridgeTriangleRaycastCallback does for a btBvhTriangleMeshShape, so the result is the same.
struct TriangleHits final : btTriangleRaycastCallback {
  TriangleHits(const btVector3& from_local, const btVector3& to_local,
               btCollisionWorld::RayResultCallback& result, const btCollisionObject* object)
      : btTriangleRaycastCallback(from_local, to_local, result.m_flags), result_(result), object_(object) {}
  btScalar reportHit(const btVector3& normal_local, btScalar fraction, int part, int triangle) override {
    btCollisionWorld::LocalShapeInfo info;
    info.m_shapePart = part;
    info.m_triangleIndex = triangle;
    const btVector3 normal_world = object_->getWorldTransform().getBasis() * normal_local;
    btCollisionWorld::LocalRayResult hit(object_, &info, normal_world, fraction);
    return result_.addSingleResult(hit, true);
  }
  btCollisionWorld::RayResultCallback& result_;
  const btCollisionObject* object_;
};

// Bullet's world with one step more between the narrowphase and the solver: the contacts of
// wall-only child shapes (the classic car's tires) with anything but a wall are removed
// (wall_only_contacts.h). A world without such shapes loses nothing.
class WallFilteredWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  void performDiscreteCollisionDetection() override {
    btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
    btDispatcher* dispatcher = getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      dropWallOnlyContacts(*dispatcher->getManifoldByIndexInternal(m));
    }
  }
};

}  // namespace

PhysicsWorld::PhysicsWorld()
    : config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<WallFilteredWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                 config_.get())) {
  // Z up, as in every Redline frame: x right, y forward, z up.
  world_->setGravity(btVector3(0, 0, static_cast<btScalar>(-units::kGravity)));
  // Static bodies never move here (addStatic places them once), so their boxes in the
  // broadphase stay right; Bullet would otherwise recompute every one each step (the track
  // mesh's included), which changes nothing but the time it takes.
  world_->setForceUpdateAllAabbs(false);
}

// Bullet's mesh interface points into arrays it does not own: they live here, with the world.
struct PhysicsWorld::MeshData {
  std::vector<float> heights;
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::vector<Surface> surfaces;  // Per triangle; empty if all asphalt.
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btTriangleInfoMap> edges;  // internal_edges.h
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

btRigidBody& PhysicsWorld::addStaticMesh(const TriangleMesh& given, double friction) {
  // No edge so long that a body's contact with it comes out wrong (long_edge_split.h); the
  // raycasts and the surfaces read the same split triangles.
  const TriangleMesh mesh = splitLongEdges(given, kMaxContactEdgeM);
  auto data = std::make_unique<MeshData>();
  for (const Vec3& v : mesh.vertices) {
    data->vertices.push_back(static_cast<btScalar>(v.x));
    data->vertices.push_back(static_cast<btScalar>(v.y));
    data->vertices.push_back(static_cast<btScalar>(v.z));
  }
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t i : t) data->indices.push_back(static_cast<int>(i));
  }
  if (!mesh.surfaces.empty()) {
    data->surfaces = mesh.surfaces;
    data->surfaces.resize(mesh.triangles.size(), Surface::Asphalt);
  }
  data->array = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(mesh.triangles.size()), data->indices.data(), 3 * static_cast<int>(sizeof(int)),
      static_cast<int>(mesh.vertices.size()), data->vertices.data(),
      3 * static_cast<int>(sizeof(btScalar)));
  // The chassis boxes' contacts with the mesh ask it for the triangles in a box every tick; it
  // answers from cached regions, the same triangles in the same order (region_cached_mesh_shape.h).
  auto shape = std::make_unique<RegionCachedMeshShape>(data->array.get(), data->vertices, data->indices);
  btBvhTriangleMeshShape* mesh_shape = shape.get();
  meshes_.push_back(std::move(data));
  btTransform at;
  at.setIdentity();
  btRigidBody& body = addStatic(std::move(shape), at, friction);
  meshes_.back()->edges = smoothInternalEdges(*mesh_shape, body);
  ray_meshes_.push_back({&body, mesh_shape, meshes_.back().get()});
  return body;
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

void PhysicsWorld::gatherNearby(const btVector3& low, const btVector3& high, const btCollisionObject* ignore,
                                NearbyTriangles& near) const {
  near.rays_low = low;
  near.rays_high = high;
  near.others_clear = !anotherBodyNear(low, high, ignore);
  const bool covered = near.valid && near.triangles.size() == ray_meshes_.size() &&
                       insideBox(near.low, near.high, low) && insideBox(near.low, near.high, high);
  if (covered) return;
  const btVector3 margin(kNearbyMarginM, kNearbyMarginM, kNearbyMarginM);
  near.low = low - margin;
  near.high = high + margin;
  near.valid = true;
  near.triangles.resize(ray_meshes_.size());
  for (std::size_t m = 0; m < ray_meshes_.size(); ++m) {
    const RayMesh& mesh = ray_meshes_[m];
    // The box in the mesh's own frame (the identity, as addStaticMesh places them), grown to
    // hold it whatever the frame.
    btVector3 local_low, local_high;
    btTransformAabb(near.low, near.high, 0, mesh.body->getWorldTransform().inverse(), local_low, local_high);
    near.triangles[m].clear();
    CollectBvhTriangles collect(near.triangles[m]);
    mesh.shape->getOptimizedBvh()->reportAabbOverlappingNodex(&collect, local_low, local_high);
  }
}

bool PhysicsWorld::anotherBodyNear(const btVector3& low, const btVector3& high,
                                   const btCollisionObject* ignore) const {
  // Clear of every other body's volume by a centimetre, far beyond the rounding of the
  // broadphase's own ray-box test, the box meets none of them: a wheel ray seldom comes near
  // another car.
  const btVector3 clear(0.01f, 0.01f, 0.01f);
  const btVector3 box_low = low - clear, box_high = high + clear;
  const btCollisionObjectArray& objects = world_->getCollisionObjectArray();
  for (int o = 0; o < objects.size(); ++o) {
    const btCollisionObject* object = objects[o];
    if (object == ignore) continue;
    bool mesh = false;
    for (const RayMesh& m : ray_meshes_) mesh = mesh || m.body == object;
    if (mesh) continue;
    // The broadphase is a btDbvtBroadphase (the constructor's), whose proxies hold their leaf.
    const auto* proxy = static_cast<const btDbvtProxy*>(object->getBroadphaseHandle());
    if (proxy == nullptr || proxy->leaf == nullptr ||
        TestAabbAgainstAabb2(box_low, box_high, proxy->leaf->volume.Mins(), proxy->leaf->volume.Maxs())) {
      return true;
    }
  }
  return false;
}

RayHit PhysicsWorld::rayTest(const btVector3& from, const btVector3& to, const btCollisionObject* ignore,
                             const NearbyTriangles& near) const {
  // Everything but `ignore` and the meshes `near` covers, through the broadphase as before.
  struct RayPastMeshes final : btCollisionWorld::ClosestRayResultCallback {
    RayPastMeshes(const btVector3& ray_from, const btVector3& ray_to, const btCollisionObject* skip,
                  const std::vector<RayMesh>& meshes)
        : ClosestRayResultCallback(ray_from, ray_to), skip_(skip), meshes_(meshes) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      if (proxy->m_clientObject == skip_) return false;
      for (const RayMesh& mesh : meshes_) {
        if (proxy->m_clientObject == mesh.body) return false;
      }
      return ClosestRayResultCallback::needsCollision(proxy);
    }
    // The triangle of the closest hit so far: Bullet's mesh shapes tell it in the hit's
    // LocalShapeInfo (m_triangleIndex), which the closest-hit callback itself drops.
    btScalar addSingleResult(btCollisionWorld::LocalRayResult& hit, bool normal_in_world) override {
      triangle = hit.m_localShapeInfo != nullptr ? hit.m_localShapeInfo->m_triangleIndex : -1;
      return ClosestRayResultCallback::addSingleResult(hit, normal_in_world);
    }
    int triangle = -1;
    const btCollisionObject* skip_;
    const std::vector<RayMesh>& meshes_;
  };
  RayPastMeshes result(from, to, ignore, ray_meshes_);
  // The broadphase hands the ray test only the bodies whose volume in its tree the ray meets:
  // where none comes near the ray's box, it would hand over none, and its walk is skipped.
  // gatherNearby asked once for the car's four rays; a ray inside their box needs no more.
  const bool inside_rays_box = insideBox(near.rays_low, near.rays_high, from) && insideBox(near.rays_low, near.rays_high, to);
  btVector3 ray_box_low = from, ray_box_high = from;
  ray_box_low.setMin(to);
  ray_box_high.setMax(to);
  const bool near_another = inside_rays_box && near.others_clear ? false : anotherBodyNear(ray_box_low, ray_box_high, ignore);
  if (near_another) world_->rayTest(from, to, result);

  for (std::size_t m = 0; m < ray_meshes_.size() && m < near.triangles.size(); ++m) {
    // The broadphase stops once a hit is at the ray's very start; so does this.
    if (result.m_closestHitFraction == btScalar(0)) break;
    const RayMesh& mesh = ray_meshes_[m];
    if (!result.ClosestRayResultCallback::needsCollision(mesh.body->getBroadphaseHandle())) continue;
    // As rayTestSingleInternal: the ray in the mesh's frame, tried against each triangle.
    const btTransform to_mesh = mesh.body->getWorldTransform().inverse();
    const btVector3 from_local = to_mesh * from, to_local = to_mesh * to;
    TriangleHits hits(from_local, to_local, result, mesh.body);
    hits.m_hitFraction = result.m_closestHitFraction;
    // The ray's box quantized as btQuantizedBvh::walkStacklessQuantizedTreeAgainstRay does; a
    // leaf whose box misses it is one that walk never hands to the triangle test either.
    btVector3 ray_low = from_local, ray_high = from_local;
    ray_low.setMin(to_local);
    ray_high.setMax(to_local);
    const btOptimizedBvh& bvh = *mesh.shape->getOptimizedBvh();
    unsigned short q_low[3], q_high[3];
    bvh.quantizeWithClamp(q_low, ray_low, 0);
    bvh.quantizeWithClamp(q_high, ray_high, 1);
    const std::vector<btScalar>& vertices = mesh.data->vertices;
    const std::vector<int>& indices = mesh.data->indices;
    // addStaticMesh makes every mesh a RegionCachedMeshShape, which keeps the leaf boxes.
    const auto& boxes = static_cast<const RegionCachedMeshShape*>(mesh.shape)->leafBoxes();
    for (const int triangle : near.triangles[m]) {
      const std::array<unsigned short, 6>& box = boxes[static_cast<std::size_t>(triangle)];
      if (!testQuantizedAabbAgainstQuantizedAabb(q_low, q_high, &box[0], &box[3])) continue;
      btVector3 corners[3];
      for (std::size_t k = 0; k < 3; ++k) {
        const auto v = 3 * static_cast<std::size_t>(indices[3 * static_cast<std::size_t>(triangle) + k]);
        corners[k] = btVector3(vertices[v], vertices[v + 1], vertices[v + 2]);
      }
      hits.processTriangle(corners, 0, triangle);
    }
  }
  RayHit hit;
  hit.hit = result.hasHit();
  hit.fraction = result.m_closestHitFraction;
  hit.point = result.m_hitPointWorld;
  hit.normal = result.m_hitNormalWorld;
  for (const RayMesh& mesh : ray_meshes_) {
    const std::vector<Surface>& tags = mesh.data->surfaces;
    if (hit.hit && mesh.body == result.m_collisionObject && result.triangle >= 0 &&
        static_cast<std::size_t>(result.triangle) < tags.size()) {
      hit.surface = tags[static_cast<std::size_t>(result.triangle)];
    }
  }
  return hit;
}

void PhysicsWorld::step(double dt_s) { world_->stepSimulation(static_cast<btScalar>(dt_s), 0); }

}  // namespace redline
