#include "assets/car_model.h"

#include "assets/mesh_import.h"

namespace redline {

Result<TriangleMesh> loadCarModel(const CarVisualModel& visual) {
  Result<TriangleMesh> mesh = importMesh(visual.path, Error{visual.path, 0, "visual.model", "", ""});
  if (!mesh) return mesh.error();
  TriangleMesh& m = mesh.value();
  for (Vec3& v : m.vertices) {
    // glTF: y up, the front towards +z, so its right is −x. Into x right, y forward, z up:
    // (x, y, z) → (−x, z, y), a proper rotation (determinant +1), so the winding is kept.
    const Vec3 p = visual.gltf_axes ? Vec3{-v.x, v.z, v.y} : v;
    v = {p.x * visual.scale + visual.offset_m[0], p.y * visual.scale + visual.offset_m[1],
         p.z * visual.scale + visual.offset_m[2]};
  }
  if (m.colours.empty()) m.colours.assign(m.vertices.size(), {0.72f, 0.05f, 0.04f});  // The R8's red.
  return mesh;
}

}  // namespace redline
