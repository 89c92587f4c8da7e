#pragma once
// Boxes and quads for procedural meshes (the city's buildings and their facades), in a frame
// turned about the vertical: `u` along the building's front, `v` across it, z up.

#include <cmath>

#include "sim/world/triangle_mesh.h"

namespace redline {

/// A horizontal frame: origin (m) and heading of its u axis (rad, from +x towards +y).
struct PlanFrame {
  double x = 0, y = 0;
  double angle_rad = 0;

  /// The world point at (u, v) in the frame and height z (m).
  [[nodiscard]] Vec3 at(double u, double v, double z) const {
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    return {x + u * c - v * s, y + u * s + v * c, z};
  }
};

/// An upright box in a frame: centre (u, v), half sizes along u and v, bottom and top (m).
struct FrameBox {
  double u = 0, v = 0;
  double half_u = 0.5, half_v = 0.5;
  double z0 = 0, z1 = 1;
};

/// Quad a, b, c, d (counter-clockwise seen from outside) as two triangles of one colour.
void addQuad(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
             const VertexColour& colour);

/// The four walls and the roof of `box` (the ground hides the bottom): ten triangles.
void addBox(TriangleMesh& mesh, const PlanFrame& frame, const FrameBox& box, const VertexColour& wall,
            const VertexColour& roof);

}  // namespace redline
