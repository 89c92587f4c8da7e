#pragma once
// The facade detail of the city's buildings (city_generator.h): windows in rows, one per floor
// and bay, each a pane in a frame standing out of the wall; ledges at the floors;
// a parapet round every roof; lift housings and plant on the top roof. Visual only and drawn
// near the eye: the renderer's coarse level keeps the shells and drops this (render/chunked_mesh.h).

#include <vector>

#include "assets/city_generator.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

struct CityDetailSettings {
  double floor_m = 3.5;          ///< Storey height (m); a tier's floors are stretched to fit it.
  double window_depth_m = 0.15;  ///< How far a window's frame stands out of the wall (m).
  double pane_out_m = 0.06;      ///< Curtain glass in front of its mullions (m): no depth fight near.
  double ledge_out_m = 0.18;     ///< A floor ledge's overhang (m) and its thickness (m).
  double ledge_thick_m = 0.22;
  double parapet_m = 0.9;        ///< Height of the wall round a roof (m).
  /// False: each framed window is its pane alone, where the frame would be, as a renderer draws
  /// it from afar (beyond some 50 m its 15 cm of relief is under a pixel at 1280×720, and its
  /// eight triangles would cost a software rasteriser their setup for nothing it can show).
  bool frames = true;
};

/// Every building's detail; the same buildings give the same mesh.
TriangleMesh cityDetail(const std::vector<Building>& buildings, const CityDetailSettings& settings = {});

}  // namespace redline
