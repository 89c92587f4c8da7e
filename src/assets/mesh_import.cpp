#include "assets/mesh_import.h"

#include <cmath>
#include <utility>

#include "assets/io/regular_file.h"
#include "assets/mesh_import_child.h"
#include "assets/mesh_structure_check.h"
#include "assets/world_bounds.h"

namespace redline {

Result<TriangleMesh> importMesh(const std::filesystem::path& file, const Error& where) {
  Error error = where;
  const std::string expected = "a mesh file (.dae, .obj, .3ds, .gltf, .glb)";
  const Result<std::string> bytes = readWholeFile(file, expected);
  if (!bytes) {
    error.expected = "a readable " + expected.substr(2);
    error.got = "'" + file.string() + "', " + bytes.error().got;
    return error;
  }
  const Result<bool> structure = checkMeshStructure(file.string(), file.extension().string(), bytes.value(), where);
  if (!structure) return structure.error();

  Result<TriangleMesh> imported = importInChild(file);
  if (!imported) {
    error.expected = imported.error().expected;
    error.got = "'" + file.string() + "': " + imported.error().got;
    return error;
  }
  TriangleMesh mesh = std::move(imported.value());
  // Every triangle's corners must be vertices (the child drops faces that are not; a reply
  // that says otherwise is not believed).
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t v : t) {
      if (v >= mesh.vertices.size()) {
        error.expected = "a mesh whose faces index its vertices";
        error.got = "'" + file.string() + "' with a face of vertex " + std::to_string(v);
        return error;
      }
    }
  }
  if (mesh.triangles.empty()) {
    error.expected = "a mesh with triangles";
    error.got = "'" + file.string() + "' with none";
    return error;
  }
  // NaN, infinite or far-off vertices would reach Bullet's tree and the renderer's bounds.
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    for (const double c : {v.x, v.y, v.z}) {
      if (!std::isfinite(c) || std::fabs(c) > kWorldHalfExtentM) {
        error.expected = std::string("vertices with finite coordinates ") + kWorldBoundsText;
        error.got = "'" + file.string() + "' vertex " + std::to_string(i) + " at (" + std::to_string(v.x) + ", " +
                    std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
        return error;
      }
    }
  }
  return mesh;
}

}  // namespace redline
