#pragma once
// Whether an imported collision mesh carries the road its centerline says it does. A mesh that
// assimp reads without complaint can still be wrong in a way only the race finds: a glTF whose
// index accessor's component type was edited to 1.5 read as as many triangles as before, in the
// wrong places, and a one-lap race ran to its 600 s limit with 111 resets at 555 km/h. So the
// surface under the centre line is looked for before a track is accepted.

#include <vector>

#include "core/error.h"
#include "sim/track/centerline.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

/// The index of the first of `samples` evenly spaced centre-line points with no triangle of
/// `mesh` under or over it within `tolerance_m` of its height, or -1 when every one has.
int firstPointWithoutSurface(const Centerline& line, const TriangleMesh& mesh, int samples, double tolerance_m);

}  // namespace redline
