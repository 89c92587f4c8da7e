#pragma once
// The flat ground under a track without terrain: squares on the renderer's chunk grid, with the
// road's asphalt cut out.
//
// Why the hole: the ground is drawn last in each chunk, after what stands on it, so that it is
// shaded only where it shows; but where the road covers it, llvmpipe still rasterises it and
// depth-tests it block by block. At the default view that was 40 % of the scene pass's
// fragment-shader calls for no pixel: 1.2 to 1.5 ms of a 16 ms frame at 1280×720.
//
// The cut runs under the kerbs, a kerb's width inside the road's edge, so that the hole's edge
// is never seen: from the road the kerb and the wall cover it, and from beyond the walls the
// ground reaching under the kerb hides the few centimetres between the road and the ground.
//
// The pieces are watertight: where a road edge crosses a square's side, both squares put the
// same corner there (computed from the same segment and the same line), and inside a square the
// triangulation keeps every corner (polygon_triangulation.h), so no triangle's edge passes a
// neighbour's corner (a T-junction, where the rasteriser's rounding opens one-pixel cracks to the
// sky).

#include "sim/track/centerline.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

struct GroundPlaneSettings {
  double cell_m = 80;             ///< Squares on whole multiples of this (m): the renderer's chunk size.
  double margin_m = 200;          ///< Beyond the centre line's box, each way (m).
  double z_m = 0;                 ///< Height of the plane (m).
  /// The corridor within this of the centre line is left out (m); 0 for the whole plane.
  double hole_half_width_m = 0;
  /// Instead, the corridor within each point's own half width less `hole_inset_m` (a road whose
  /// width varies round the lap).
  bool hole_follows_road = false;
  double hole_inset_m = 0;
};

/// Triangles counter-clockwise seen from above, each inside one square of the grid, in `colour`.
/// A square the cut cannot be made in (a road edge that loops on itself there) is kept whole.
[[nodiscard]] TriangleMesh groundPlane(const Centerline& line, const GroundPlaneSettings& settings,
                                       VertexColour colour);

}  // namespace redline
