#pragma once
// The triangles of a circuit's dressing (scenery_layout.h says where each thing stands and why).
// Everything is built here, procedurally, in the project's own colours: no texture, no file.
//
// Barriers cover the track builder's plain visual walls (which stay, at the road's edge, under
// them): their faces stand 3 cm in front of the wall, towards the road, so that they hide it
// without fighting it for depth; a car that touches the collision wall (at the edge itself) is
// then a few centimetres into the painted face, which nobody sees from the chase camera.

#include <array>

#include "assets/scenery/scenery_layout.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

/// How far in front of the wall (towards the road) a barrier's face stands (m).
inline constexpr double kBarrierFaceInsetM = 0.03;
/// The concrete barrier's height (m): a little over the visual wall (kVisualWallHeightM, 1.1)
/// so that its top edge covers the wall's.
inline constexpr double kConcreteHeightM = 1.14;
/// The catch fence's height over the ground (m) and where it stands behind the wall (m).
inline constexpr double kFenceHeightM = 4.2;
inline constexpr double kFenceBehindWallM = 0.5;
inline constexpr int kStartLights = 5;

struct SceneryMeshes {
  /// World-space, opaque: barriers, fence posts, stands, gantry, boards, lamps, painted lines.
  TriangleMesh opaque;
  /// World-space, drawn translucent: the catch fences' mesh panels.
  TriangleMesh fence;
  /// The gantry's five light pods (two lamps each), off and on: pod k (0 the leftmost seen from
  /// the grid, lit first) is triangles [k·pod_triangles, (k + 1)·pod_triangles) of each.
  TriangleMesh lights_off, lights_on;
  int pod_triangles = 0;
  /// One of each prop in its own frame (base at the origin, z up), for instancing.
  TriangleMesh tree, bush;
  /// The same for a software rasteriser's low preset: fewer facets, no undersides.
  TriangleMesh tree_low, bush_low;
};

SceneryMeshes buildSceneryMeshes(const Track& track, const SceneryLayout& layout);

/// A conifer about 7.5 m tall, trunk and three tiers; a bush about 1.4 m.
TriangleMesh coniferMesh();
TriangleMesh bushMesh();
/// The low preset's: a conifer in two tiers of six facets, a bush in two rings (a third of the
/// triangles: on llvmpipe the trees were a quarter of a frame).
TriangleMesh coniferMeshLow();
TriangleMesh bushMeshLow();

/// The seven segments lit for a digit 0–9 (a, b, c, d, e, f, g: top, top right, bottom right,
/// bottom, bottom left, top left, middle), as on the boards' numbers.
std::array<bool, 7> sevenSegments(int digit);

}  // namespace redline
