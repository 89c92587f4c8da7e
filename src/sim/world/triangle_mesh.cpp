#include "sim/world/triangle_mesh.h"

namespace redline {

void TriangleMesh::append(const TriangleMesh& other) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  if (!other.colours.empty() || !colours.empty()) {
    colours.resize(vertices.size() - other.vertices.size(), {0.5f, 0.5f, 0.5f});
    if (other.colours.empty()) {
      colours.resize(vertices.size(), {0.5f, 0.5f, 0.5f});
    } else {
      colours.insert(colours.end(), other.colours.begin(), other.colours.end());
    }
  }
  if (!other.surfaces.empty() || !surfaces.empty()) {
    surfaces.resize(triangles.size(), Surface::Asphalt);
    if (other.surfaces.empty()) {
      surfaces.resize(triangles.size() + other.triangles.size(), Surface::Asphalt);
    } else {
      surfaces.insert(surfaces.end(), other.surfaces.begin(), other.surfaces.end());
    }
  }
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

}  // namespace redline
