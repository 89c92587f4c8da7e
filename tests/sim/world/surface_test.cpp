// Surface identity on a wheel's ray: the tag of the mesh triangle it hits, and the table.

#include "sim/world/surface.h"

#include <gtest/gtest.h>

#include "sim/world/nearby_triangles.h"
#include "sim/world/physics_world.h"
#include "sim/world/triangle_mesh.h"

namespace redline {
namespace {

// Two 10 m squares side by side at z = 0: x < 0 is `left`, x > 0 is `right`.
TriangleMesh twoSquares(Surface left, Surface right) {
  TriangleMesh mesh;
  mesh.vertices = {{-10, 0, 0}, {0, 0, 0}, {0, 10, 0}, {-10, 10, 0}, {10, 0, 0}, {10, 10, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  mesh.surfaces = {left, left, right, right};
  return mesh;
}

RayHit downAt(PhysicsWorld& world, double x, double y) {
  const btVector3 from(static_cast<btScalar>(x), static_cast<btScalar>(y), 1);
  const btVector3 to(static_cast<btScalar>(x), static_cast<btScalar>(y), -1);
  NearbyTriangles near;
  world.gatherNearby(from - btVector3(1, 1, 1), to + btVector3(1, 1, 1), nullptr, near);
  return world.rayTest(from, to, nullptr, near);
}

TEST(Surface, TheRayReturnsTheTagOfTheTriangleItHits) {
  PhysicsWorld world;
  world.addStaticMesh(twoSquares(Surface::Grass, Surface::Gravel), 0.9);
  const RayHit on_grass = downAt(world, -5, 3);
  const RayHit on_gravel = downAt(world, 5, 7);
  ASSERT_TRUE(on_grass.hit);
  ASSERT_TRUE(on_gravel.hit);
  EXPECT_EQ(on_grass.surface, Surface::Grass);
  EXPECT_EQ(on_gravel.surface, Surface::Gravel);
}

TEST(Surface, AnUntaggedMeshIsAsphalt) {
  PhysicsWorld world;
  TriangleMesh mesh = twoSquares(Surface::Gravel, Surface::Gravel);
  mesh.surfaces.clear();
  world.addStaticMesh(mesh, 0.9);
  const RayHit hit = downAt(world, 5, 5);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.surface, Surface::Asphalt);
}

TEST(Surface, AppendKeepsEachTrianglesTag) {
  TriangleMesh road = twoSquares(Surface::Asphalt, Surface::Asphalt);
  road.surfaces.clear();  // Untagged: asphalt.
  road.append(twoSquares(Surface::Grass, Surface::Gravel));
  ASSERT_EQ(road.surfaces.size(), road.triangles.size());
  EXPECT_EQ(road.surfaces[0], Surface::Asphalt);
  EXPECT_EQ(road.surfaces[4], Surface::Grass);
  EXPECT_EQ(road.surfaces[7], Surface::Gravel);
}

TEST(Surface, TheTableIsAsphaltRelative) {
  EXPECT_EQ(surfaceSettings(Surface::Asphalt).grip_factor, 1.0);
  EXPECT_EQ(surfaceSettings(Surface::Asphalt).added_rolling_resistance, 0.0);
  for (const Surface s : {Surface::Grass, Surface::Gravel}) {
    EXPECT_LT(surfaceSettings(s).grip_factor, 1.0);
    EXPECT_GT(surfaceSettings(s).added_rolling_resistance, 0.0);
  }
  EXPECT_EQ(surfaceNamed("gravel"), Surface::Gravel);
  EXPECT_EQ(surfaceNamed("grass"), Surface::Grass);
  EXPECT_FALSE(surfaceNamed("sand").has_value());
}

}  // namespace
}  // namespace redline
