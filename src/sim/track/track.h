#pragma once
// A track as the simulation sees it: its centerline (the track model), the collision mesh the
// cars drive on and hit, and the visual mesh the renderer draws (separate, report 5.1–5.2,
// lying exactly on top of each other). Built by assets/ from a spec or imported meshes.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/track/centerline.h"
#include "sim/track/occluder.h"
#include "sim/vehicle/pose.h"
#include "sim/world/heightfield.h"
#include "sim/world/triangle_mesh.h"

class btRigidBody;

namespace redline {

class PhysicsWorld;

struct Track {
  std::string name;
  Centerline centerline;
  TriangleMesh collision;
  TriangleMesh visual;
  /// Drawn only near the eye, over `visual` (the city's facades); built only for a renderer
  /// (TrackBuildOptions), since nothing else looks at it.
  TriangleMesh visual_detail;
  /// The same detail as seen from afar: the windows' panes without their frames.
  TriangleMesh visual_detail_far;
  /// Every visual triangle is wound counter-clockwise seen from the side it is seen from (up, or
  /// towards the road; buildings outwards), as the procedural builder makes them: a renderer may
  /// cull back faces. False for an imported mesh.
  bool visual_one_sided = false;
  /// The first `visual_casters` triangles of `visual` cast shadows (walls, buildings); the rest
  /// (road, ground) only receive them, so a shadow map can leave them out. SIZE_MAX: all cast.
  std::size_t visual_casters = SIZE_MAX;
  /// The solid boxes of `visual` (the city's tiers, as drawn there), for occlusion culling.
  /// Empty for an imported mesh: nobody said what in it is solid.
  std::vector<Occluder> occluders;
  Heightfield terrain;   ///< Ground under and around the road; empty for a flat track.
  int sectors = 3;
  double wall_height_m = 5;
  /// Run-off between each road edge and its wall (m): the walls stand this far out; 0 for none.
  double runoff_m = 0;

  /// Grid slot `slot` behind the start line: two columns, 12 m between rows.
  [[nodiscard]] Pose gridPose(int slot) const;
  /// On the road at centerline point `index`, `left_m` left of the centre, heading along the
  /// lap and rolled with the road's banking: where a car is put back on the road.
  [[nodiscard]] Pose roadPose(int index, double left_m = 0) const;
};

/// Adds the collision mesh to the world as one static body; returns it (wall contacts are
/// contacts with it).
const btRigidBody& addTrackToWorld(PhysicsWorld& world, const Track& track);

}  // namespace redline
