#pragma once
// Where a circuit's dressing stands (issue 17 item 8), as a pure function of the built track: its
// walls (at the road's edges), its centreline's curvature and its start line. Nothing here draws;
// scenery_meshes.h turns a layout into triangles, render/passes/scenery_pass.h draws them.
//
// The rules, each from what a real circuit does and why:
// - barriers: tyre walls on the outside of bends (where a car that runs wide arrives), concrete
//   with a painted stripe along the main straight (the pit wall and the grandstands' side) and
//   everywhere in a city, steel guardrail elsewhere;
// - catch fences behind the concrete and the tyre walls: where spectators stand (the straight,
//   the outside of bends);
// - grandstands on the outside of the main straight, a gantry with the start lights over the
//   start line, distance boards 300, 200 and 100 m before each braking zone (where the curvature
//   rises after a straight);
// - trees and bushes off the road, clear of it by a run-off's width, never on a stand;
// - in a city (a track with buildings): street lamps along both kerbs and zebra crossings.

#include <cstdint>
#include <vector>

#include "core/vec3.h"
#include "sim/track/track.h"

namespace redline {

enum class BarrierKind : std::uint8_t { Concrete, Guardrail, TyreWall };

struct ScenerySettings {
  /// A bend this tight or tighter (radius, m) gets tyres on its outside.
  double tyre_wall_radius_m = 160;
  /// The curvature is averaged over this much road either side before it is judged (m): a
  /// corner, not one kinked sample.
  double curvature_window_m = 25;
  /// Tyres run on past the bend's exit this far (m): a car runs wide out of a corner.
  double tyre_exit_m = 40;
  /// The main straight: this far either side of the start line has concrete (m).
  double main_straight_m = 220;
  /// A braking zone follows at least this much road straighter than `straight_radius_m` (m).
  double straight_before_brake_m = 300;
  double straight_radius_m = 400;
  /// ... and begins where the bend is this tight (radius, m).
  double brake_radius_m = 200;
  /// Trees stand at least this far beyond the road's edge (m), bushes `bush_clearance_m`: beyond
  /// the walls and the run-off.
  double tree_clearance_m = 14;
  double bush_clearance_m = 7;
  /// ... and no farther than this from it (m): beyond, nobody sees them.
  double tree_reach_m = 140;
  /// Spacing of the grid trees are scattered on (m): one candidate a cell.
  double tree_spacing_m = 11;
  std::uint32_t seed = 17;
};

/// Centreline points [first, first + count) (wrapping) with one kind of barrier on one side.
struct BarrierRun {
  int side = 1;  ///< +1 the left wall, −1 the right.
  int first = 0;
  int count = 0;
  BarrierKind kind = BarrierKind::Concrete;
};

/// A prop stood on the ground: its base, its heading (rad, from +x towards +y) and its size.
struct PropPlacement {
  Vec3 base;
  double yaw_rad = 0;
  double scale = 1;   ///< Uniform, about 1.
};

/// A grandstand: its front edge's middle on the ground, facing `yaw_rad` (towards the road).
struct Grandstand {
  Vec3 front;
  double yaw_rad = 0;
  double length_m = 60;
  double depth_m = 9;
};

/// The gantry over the start line: its feet beyond both walls.
struct Gantry {
  Vec3 left_foot, right_foot;  ///< On the ground (m).
  Vec3 facing;                 ///< Unit, in the ground plane: towards the grid (against travel).
  double beam_height_m = 6.5;  ///< Above the road at the start line.
};

/// A distance board behind a wall, facing the cars that come up to it.
struct DistanceBoard {
  Vec3 base;        ///< Its post's foot (m).
  Vec3 facing;      ///< Unit, towards the oncoming cars.
  int metres = 100; ///< 300, 200 or 100 to the braking point.
  int point = 0;    ///< The centreline point it stands beside.
};

/// A zebra crossing across the road at a centreline point.
struct Crossing {
  int point = 0;
};

struct SceneryLayout {
  std::vector<BarrierRun> barriers;
  /// Per centreline point and side (index 2·i for the left, 2·i + 1 for the right): whether a
  /// catch fence stands behind the wall there.
  std::vector<bool> fenced;
  std::vector<Grandstand> stands;
  Gantry gantry;
  std::vector<DistanceBoard> boards;
  /// The braking points the boards count down to (centreline indices).
  std::vector<int> braking_points;
  /// In a random order, so that drawing the first k of them thins them evenly (density by preset).
  std::vector<PropPlacement> trees, bushes;
  std::vector<PropPlacement> lamps;  ///< A city's street lamps, facing the road.
  std::vector<Crossing> crossings;
  bool city = false;
};

/// The barrier kind at each centreline point on one side (+1 left, −1 right): the runs'
/// rules (above) before they are merged into runs.
std::vector<BarrierKind> barrierKinds(const Centerline& line, int side, bool city, const ScenerySettings& s = {});

/// The curvature averaged over `window_m` of road either side of each point (1/m, signed).
std::vector<double> smoothedCurvature(const Centerline& line, double window_m);

/// Centreline points where a braking zone begins: the bend tightens past `brake_radius_m`
/// after at least `straight_before_brake_m` of road straighter than `straight_radius_m`.
std::vector<int> brakingPoints(const Centerline& line, const ScenerySettings& s = {});

/// Distance in plan from `p` to the road's nearer edge (m; negative on the road), over every
/// segment of the centreline.
double distanceBeyondRoadEdge(const Centerline& line, const Vec3& p);

/// The ground's height under (x, y): the terrain where there is one, else the flat ground the
/// builder lays a few centimetres under the lowest point of the road.
double groundHeight(const Track& track, double x, double y);

/// The line the walls stand on: the centreline with each half width grown by the track's run-off
/// (track_builder.h moves the walls out by `runoff_m`), the centreline itself without one. The
/// barriers, fences, gantry, stands, boards and trees stand from the walls, not the road's edge.
Centerline wallLine(const Track& track);

SceneryLayout layScenery(const Track& track, const ScenerySettings& s = {});

}  // namespace redline
