#pragma once
// What the track mesh's caches of nearby triangles share (physics_world.cpp's wheel rays,
// region_cached_mesh_shape.cpp's chassis contacts): whether a point is inside a box, and the
// triangles of a Bullet BVH whose leaves overlap a box, in the order Bullet's own walk visits them,
// so that a cached list tried in order gives the very hits and contacts a fresh walk would.

#include <btBulletCollisionCommon.h>

#include <vector>

namespace redline {

inline bool insideBox(const btVector3& low, const btVector3& high, const btVector3& p) {
  return p.x() >= low.x() && p.y() >= low.y() && p.z() >= low.z() && p.x() <= high.x() && p.y() <= high.y() &&
         p.z() <= high.z();
}

/// Appends each overlapping leaf's triangle index to `out`.
struct CollectBvhTriangles final : btNodeOverlapCallback {
  explicit CollectBvhTriangles(std::vector<int>& out) : out_(out) {}
  void processNode(int /*part*/, int triangle) override { out_.push_back(triangle); }
  std::vector<int>& out_;
};

}  // namespace redline
