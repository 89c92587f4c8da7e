#include "sim/world/wall_only_contacts.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

namespace redline {
namespace {

// btCollisionShape's user index is -1 unless set; this value marks a wall-only child. Nothing
// else in Redline sets a shape's user index.
constexpr int kWallOnlyUserIndex = 0x7a11;

/// The child of `object`'s compound shape that a contact point names, or null where the object
/// is not a compound or the index is not one of its children.
const btCollisionShape* childShape(const btCollisionObject* object, int child_index) {
  const btCollisionShape* shape = object->getCollisionShape();
  if (!shape->isCompound()) return nullptr;
  const auto* compound = static_cast<const btCompoundShape*>(shape);
  if (child_index < 0 || child_index >= compound->getNumChildShapes()) return nullptr;
  return compound->getChildShape(child_index);
}

bool wallOnlyChild(const btCollisionObject* object, int child_index) {
  const btCollisionShape* child = childShape(object, child_index);
  return child != nullptr && isWallOnly(*child);
}

/// Whether triangle `triangle` of part `part` of a static triangle mesh faces sideways: a wall.
/// Judged by the triangle's own face normal, not the contact's: a tire pressed into the road near
/// a triangle's edge gets a contact normal from the edge, tilted anywhere (the 1000-sequence soak
/// rolled twice as many cars when the contact normal decided), while the face says what the
/// triangle is. Anything but a mesh (the proving ground's plane, a terrain) is ground.
bool wallTriangle(const btCollisionObject* object, int part, int triangle) {
  const btCollisionShape* shape = object->getCollisionShape();
  if (shape->getShapeType() != TRIANGLE_MESH_SHAPE_PROXYTYPE || part < 0 || triangle < 0) return false;
  const btStridingMeshInterface* mesh = static_cast<const btTriangleMeshShape*>(shape)->getMeshInterface();
  if (part >= mesh->getNumSubParts()) return false;
  const unsigned char* vertices = nullptr;
  const unsigned char* indices = nullptr;
  int vertex_count = 0, vertex_stride = 0, index_stride = 0, face_count = 0;
  PHY_ScalarType vertex_type = PHY_FLOAT, index_type = PHY_INTEGER;
  mesh->getLockedReadOnlyVertexIndexBase(&vertices, vertex_count, vertex_type, vertex_stride, &indices,
                                          index_stride, face_count, index_type, part);
  bool wall = false;
  // PhysicsWorld::addStaticMesh builds float vertices and int indices; another layout is not one
  // of our meshes and counts as ground.
  if (triangle < face_count && vertex_type == PHY_FLOAT && index_type == PHY_INTEGER) {
    const auto* face = reinterpret_cast<const int*>(indices + static_cast<std::ptrdiff_t>(triangle) * index_stride);
    btVector3 corner[3];
    for (int k = 0; k < 3; ++k) {
      const auto* v = reinterpret_cast<const float*>(vertices + static_cast<std::ptrdiff_t>(face[k]) * vertex_stride);
      corner[k] = btVector3(v[0], v[1], v[2]) * mesh->getScaling();
    }
    btVector3 normal = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
    normal = object->getWorldTransform().getBasis() * normal;
    const btScalar length = normal.length();
    wall = length > 0 && std::fabs(normal.z()) < kWallNormalMaxZ * length;
  }
  mesh->unLockReadOnlyVertexBase(part);
  return wall;
}

}  // namespace

void markWallOnly(btCollisionShape& shape) { shape.setUserIndex(kWallOnlyUserIndex); }

bool isWallOnly(const btCollisionShape& shape) { return shape.getUserIndex() == kWallOnlyUserIndex; }

int dropWallOnlyContacts(btPersistentManifold& manifold) {
  const btCollisionObject* body0 = manifold.getBody0();
  const btCollisionObject* body1 = manifold.getBody1();
  if (!body0->getCollisionShape()->isCompound() && !body1->getCollisionShape()->isCompound()) return 0;
  int removed = 0;
  // Backwards: removeContactPoint moves the last point into the removed one's slot.
  for (int c = manifold.getNumContacts() - 1; c >= 0; --c) {
    const btManifoldPoint& point = manifold.getContactPoint(c);
    const bool wall_only0 = wallOnlyChild(body0, point.m_index0);
    const bool wall_only1 = wallOnlyChild(body1, point.m_index1);
    if (!wall_only0 && !wall_only1) continue;
    // Kept only against a wall triangle of a static mesh (the track's barriers).
    const btCollisionObject* other = wall_only0 ? body1 : body0;
    const int part = wall_only0 ? point.m_partId1 : point.m_partId0;
    const int triangle = wall_only0 ? point.m_index1 : point.m_index0;
    const bool wall = wall_only0 != wall_only1 && other->isStaticObject() && wallTriangle(other, part, triangle);
    if (wall) continue;
    manifold.removeContactPoint(c);
    ++removed;
  }
  return removed;
}

}  // namespace redline
