#pragma once
// Child shapes of a compound body that meet walls and nothing else: a car's tires. The raycast
// wheels already carry the car on the road, so a tire collider must not touch the road (it would
// fight the suspension), but a real car that slides into a barrier meets it with its tires'
// outer shoulders, at road level, below the centre of mass (design.md, "The classic's bowl
// rollovers").
//
// Bullet filters pairs of collision objects (the broadphase's filter, the dispatcher's
// needsCollision and near callback), never one child shape of a compound against one triangle of
// a mesh, and the road and the walls are one mesh (track.h). So the filter works on the contact
// points: after the narrowphase (btCollisionWorld::performDiscreteCollisionDetection) and before
// the solver, every point whose compound side is a child marked wall-only is removed unless it
// is on a wall triangle (its face within 45° of vertical) of a static mesh. Each point records the child's index
// (btCompoundCollisionAlgorithm sets it as the shape identifier of its side) and the manifold
// keeps it, so the test is exact; the points are made again by the next tick's narrowphase and
// removed again, so nothing persists.

#include <LinearMath/btScalar.h>

class btCollisionShape;
class btPersistentManifold;

namespace redline {

/// A face normal with |n_z| below this is a wall's (within 45° of horizontal), as
/// PhysicsWorld::touchesWall judges a wall hit by its contact normal.
inline constexpr btScalar kWallNormalMaxZ = btScalar(0.7071);

/// Marks a child shape (its user index) as meeting walls only. The shape must not be shared
/// with bodies that should meet the road.
void markWallOnly(btCollisionShape& shape);
[[nodiscard]] bool isWallOnly(const btCollisionShape& shape);

/// Removes the points of `manifold` that a wall-only child of either body makes with anything
/// but a wall triangle of a static mesh. Returns how many it removed.
int dropWallOnlyContacts(btPersistentManifold& manifold);

}  // namespace redline
