#pragma once
// A triangle mesh as plain data: what the track builder makes and Bullet's static mesh shape
// (btBvhTriangleMeshShape) and the renderer consume.

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.h"
#include "sim/world/surface.h"

namespace redline {

/// A vertex colour: RGB, each 0..1.
using VertexColour = std::array<float, 3>;

struct TriangleMesh {
  std::vector<Vec3> vertices;                        ///< (m)
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< Counter-clockwise seen from outside.
  std::vector<VertexColour> colours;         ///< Per vertex, RGB 0..1; empty if none.
  /// Per triangle, what a wheel on it rolls on; empty if all asphalt.
  std::vector<Surface> surfaces;

  [[nodiscard]] std::size_t triangleCount() const { return triangles.size(); }
  /// Appends `other`, offsetting its indices.
  void append(const TriangleMesh& other);
};

}  // namespace redline
