// Fuzzes the track mesh import (assets/mesh_import.h, through assimp), which reads only from a
// path whose extension picks the importer. Byte 0 picks the format (below), the rest is the file.
#include <array>
#include <cstddef>
#include <cstdint>

#include "assets/mesh_import.h"
#include "fuzz_support.h"

using namespace redline;

namespace {

// The formats the track spec documents (assets/mesh_import.h), in a fixed order so that a seed's
// first byte keeps its meaning: 0 obj, 1 gltf, 2 glb, 3 dae, 4 3ds.
constexpr std::array<const char*, 5> kExtensions{".obj", ".gltf", ".glb", ".dae", ".3ds"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  fuzz::ScratchFile file(std::string("mesh") + kExtensions[data[0] % kExtensions.size()]);
  const Error where{"fuzz/track.toml", 4, "track.collision_mesh", "", ""};
  const Result<TriangleMesh> mesh = importMesh(file.write(fuzz::asText(data + 1, size - 1)), where);
  if (!mesh) {
    fuzz::checkOneLine(mesh.error());
    return 0;
  }
  const TriangleMesh& m = mesh.value();
  fuzz::check(!m.triangles.empty(), "a mesh with triangles");
  fuzz::check(m.colours.empty() || m.colours.size() == m.vertices.size(), "a colour per vertex or none");
  // Bullet's triangle mesh indexes the vertices with these, unchecked.
  for (const auto& t : m.triangles) {
    for (std::uint32_t i : t) fuzz::check(i < m.vertices.size(), "triangle indices within the vertices");
  }
  for (const Vec3& v : m.vertices) {
    fuzz::checkFinite(v.x, "vertex x");
    fuzz::checkFinite(v.y, "vertex y");
    fuzz::checkFinite(v.z, "vertex z");
  }
  return 0;
}
