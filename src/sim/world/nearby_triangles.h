#pragma once
// The static meshes' triangles around one car, for its wheel rays. A wheel ray through the world
// walks the track mesh's whole BVH (6000 triangles on Greeble City) from the root, four times a
// car every tick, for a ray under a metre long; the car moves a few decimetres a tick. So each car
// keeps the triangles whose BVH leaves overlap a box around its wheels, a few metres larger than
// the rays need, and refreshes them only when its rays leave that box (PhysicsWorld::rayTest).
//
// The list is in the BVH's leaf order, the order its ray walk visits them in, and holds every
// triangle that walk could hand the ray test (a superset: a triangle the walk would have culled
// cannot be hit), so the closest hit is the walk's bit for bit, ties between triangles included.

#include <LinearMath/btVector3.h>

#include <vector>

namespace redline {

struct NearbyTriangles {
  btVector3 low{0, 0, 0};   ///< The box the lists cover (m); empty until the first refresh.
  btVector3 high{0, 0, 0};
  bool valid = false;
  /// Per static mesh of the world (in the order they were added), its triangles in the box.
  std::vector<std::vector<int>> triangles;
  /// This tick's rays' box (m), and whether every body but the car and the meshes stays clear
  /// of it in the broadphase: then no ray inside it need ask the broadphase at all.
  btVector3 rays_low{0, 0, 0};
  btVector3 rays_high{0, 0, 0};
  bool others_clear = false;
};

}  // namespace redline
