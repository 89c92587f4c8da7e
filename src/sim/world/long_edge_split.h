#pragma once
// Static meshes with no edge longer than a car's contacts can trust.
//
// Bullet (single precision, as Debian builds it) finds a convex body's contact with a triangle by
// GJK/EPA on the pair, whose support points lie at the triangle's corners. When those corners are
// hundreds of metres from the contact, the contact normal comes out wrong by tens of degrees: a
// car scraping one 300 m or 1200 m wall triangle at 95 km/h got normals 33° off the wall's and
// was stopped dead or thrown up the wall, with the box body and the car-shaped one alike
// (tests/sim/world/body_contacts_test.cpp). With the wall in 10 m and 20 m panels the same scrape
// yawed the car at most 0.035 and 0.045 rad/s, 30 m 0.062, 50 m 0.22 (and pushed it forwards),
// 80 m bounced it off. The track builder's walls are 4–7 m panels; an imported collision mesh or
// a test's ground may have far longer edges, so PhysicsWorld splits every static mesh to
// kMaxContactEdgeM before Bullet sees it.

#include "sim/world/triangle_mesh.h"

namespace redline {

/// The longest edge a static mesh keeps (m): twice the 10 m panels that scraped cleanly, within
/// the 20 m that did (long_edge_split.h).
inline constexpr double kMaxContactEdgeM = 20.0;

/// `mesh` with every edge longer than `max_edge_m` bisected, the longest first, splitting both
/// triangles that share it, so that the result has no T-junctions: each new vertex is a vertex
/// of every triangle along its edge. Orientation, surfaces and the surface's area are kept;
/// colours are interpolated. A mesh with no long edge comes back unchanged.
[[nodiscard]] TriangleMesh splitLongEdges(const TriangleMesh& mesh, double max_edge_m);

}  // namespace redline
