#include "sim/world/region_cached_mesh_shape.h"

#include <BulletCollision/BroadphaseCollision/btQuantizedBvh.h>
#include <BulletCollision/CollisionShapes/btOptimizedBvh.h>
#include <BulletCollision/CollisionShapes/btStridingMeshInterface.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <LinearMath/btAabbUtil2.h>

#include <algorithm>

#include "sim/world/bvh_leaves.h"

namespace redline {
namespace {

// How far a region reaches beyond the query that made it (m): a car at 300 km/h moves 35 cm a
// tick, so its region lasts about four ticks.
constexpr btScalar kRegionMarginM = 1.5;



}  // namespace

RegionCachedMeshShape::RegionCachedMeshShape(btStridingMeshInterface* mesh, const std::vector<btScalar>& vertices,
                                             const std::vector<int>& indices)
    : btBvhTriangleMeshShape(mesh, true), bvh_(getOptimizedBvh()), vertices_(vertices), indices_(indices) {
  // The build fills the first 2n - 1 nodes (a binary tree over n leaves); the array holds one
  // more, zeroed, which reads as a leaf of triangle 0 with an empty box.
  const std::size_t triangles = indices.size() / 3;
  leaf_boxes_.resize(triangles);
  const QuantizedNodeArray& nodes = bvh_->getQuantizedNodeArray();
  const int built = std::min(nodes.size(), 2 * static_cast<int>(triangles) - 1);
  for (int n = 0; n < built; ++n) {
    const btQuantizedBvhNode& node = nodes[n];
    if (!node.isLeafNode()) continue;
    std::array<unsigned short, 6>& box = leaf_boxes_[static_cast<std::size_t>(node.getTriangleIndex())];
    for (std::size_t k = 0; k < 3; ++k) {
      box[k] = node.m_quantizedAabbMin[k];
      box[3 + k] = node.m_quantizedAabbMax[k];
    }
  }
}

void RegionCachedMeshShape::processAllTriangles(btTriangleCallback* callback, const btVector3& aabbMin,
                                                const btVector3& aabbMax) const {
  Region* region = nullptr;
  for (Region& r : regions_) {
    if (r.valid && insideBox(r.low, r.high, aabbMin) && insideBox(r.low, r.high, aabbMax)) {
      region = &r;
      break;
    }
  }
  if (region == nullptr) {
    // The region used longest ago makes way.
    region = &*std::min_element(regions_.begin(), regions_.end(),
                                [](const Region& a, const Region& b) { return a.last_used < b.last_used; });
    const btVector3 margin(kRegionMarginM, kRegionMarginM, kRegionMarginM);
    region->low = aabbMin - margin;
    region->high = aabbMax + margin;
    region->valid = true;
    region->triangles.clear();
    CollectBvhTriangles collect(region->triangles);
    bvh_->reportAabbOverlappingNodex(&collect, region->low, region->high);
  }
  region->last_used = ++uses_;

  // The query quantized as reportAabbOverlappingNodex does, and each leaf tested as its walk
  // tests it; the vertices read and scaled as btBvhTriangleMeshShape's own node callback does.
  unsigned short q_low[3], q_high[3];
  bvh_->quantizeWithClamp(q_low, aabbMin, 0);
  bvh_->quantizeWithClamp(q_high, aabbMax, 1);
  const btVector3& scale = m_meshInterface->getScaling();
  for (const int triangle : region->triangles) {
    const std::array<unsigned short, 6>& box = leaf_boxes_[static_cast<std::size_t>(triangle)];
    if (!testQuantizedAabbAgainstQuantizedAabb(q_low, q_high, &box[0], &box[3])) continue;
    btVector3 corners[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const auto v = 3 * static_cast<std::size_t>(indices_[3 * static_cast<std::size_t>(triangle) + k]);
      corners[k] = btVector3(vertices_[v] * scale.getX(), vertices_[v + 1] * scale.getY(),
                             vertices_[v + 2] * scale.getZ());
    }
    callback->processTriangle(corners, 0, triangle);
  }
}

}  // namespace redline
