#pragma once
// The track's collision mesh, answering "which triangles overlap this box" from a few cached
// regions instead of a walk of its BVH from the root. Bullet asks that for every car against the
// track every tick (btConvexConcaveCollisionAlgorithm, the chassis box against the mesh), and a
// car moves a few decimetres a tick.
//
// A region lists the BVH leaves overlapping a box a little larger than the query that made it,
// in leaf order. A query inside a region hands over exactly the leaves whose quantized box meets
// the query's quantized box, in leaf order: the set and order the BVH walk itself hands over
// (btQuantizedBvh::walkStacklessQuantizedTree), with the same vertices, so the contacts are
// Bullet's bit for bit.

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>

#include <array>
#include <vector>

namespace redline {

class RegionCachedMeshShape final : public btBvhTriangleMeshShape {
 public:
  /// `vertices` (x, y, z floats) and `indices` (three a triangle) are the arrays `mesh` reads;
  /// they must outlive the shape.
  RegionCachedMeshShape(btStridingMeshInterface* mesh, const std::vector<btScalar>& vertices,
                        const std::vector<int>& indices);

  void processAllTriangles(btTriangleCallback* callback, const btVector3& aabbMin,
                           const btVector3& aabbMax) const override;

  /// Each triangle's BVH leaf box, quantized as the BVH holds it (min x y z, max x y z).
  [[nodiscard]] const std::vector<std::array<unsigned short, 6>>& leafBoxes() const { return leaf_boxes_; }

 private:
  struct Region {
    btVector3 low{0, 0, 0};
    btVector3 high{0, 0, 0};
    std::vector<int> triangles;
    unsigned last_used = 0;
    bool valid = false;
  };
  /// One region a car, with room: ten cars race, and two close together share one.
  static constexpr std::size_t kRegions = 32;

  btOptimizedBvh* bvh_;  // The base's, which offers it only through a non-const getter.
  const std::vector<btScalar>& vertices_;
  const std::vector<int>& indices_;
  std::vector<std::array<unsigned short, 6>> leaf_boxes_;
  mutable std::array<Region, kRegions> regions_;
  mutable unsigned uses_ = 0;
};

}  // namespace redline
