#include "sim/world/proving_ground.h"

#include <btBulletDynamicsCommon.h>

#include "sim/world/physics_world.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

void addProvingGround(PhysicsWorld& world) {
  btTransform at;
  at.setIdentity();
  world.addStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), at,
                  kProvingGroundFriction);
}

void addProvingGround(PhysicsWorld& world, Surface surface) {
  if (surface == Surface::Asphalt) {
    addProvingGround(world);
    return;
  }
  const double h = kSurfacedGroundHalfSideM;
  TriangleMesh ground;
  ground.vertices = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  ground.triangles = {{0, 1, 2}, {0, 2, 3}};  // Counter-clockwise from above: facing up.
  ground.surfaces = {surface, surface};
  world.addStaticMesh(ground, kProvingGroundFriction);
}

}  // namespace redline
