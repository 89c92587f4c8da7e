#include "assets/mesh_builder.h"

namespace redline {

void addQuad(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
             const VertexColour& colour) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3* p : {&a, &b, &c, &d}) {
    mesh.vertices.push_back(*p);
    mesh.colours.push_back(colour);
  }
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
}

void addBox(TriangleMesh& mesh, const PlanFrame& frame, const FrameBox& box, const VertexColour& wall,
            const VertexColour& roof) {
  const double u0 = box.u - box.half_u, u1 = box.u + box.half_u;
  const double v0 = box.v - box.half_v, v1 = box.v + box.half_v;
  // Corners counter-clockwise seen from above, so each wall below runs anticlockwise from outside.
  const double corners[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  for (int k = 0; k < 4; ++k) {
    const double* p = corners[k];
    const double* q = corners[(k + 1) % 4];
    addQuad(mesh, frame.at(p[0], p[1], box.z0), frame.at(q[0], q[1], box.z0), frame.at(q[0], q[1], box.z1),
            frame.at(p[0], p[1], box.z1), wall);
  }
  addQuad(mesh, frame.at(u0, v0, box.z1), frame.at(u1, v0, box.z1), frame.at(u1, v1, box.z1),
          frame.at(u0, v1, box.z1), roof);
}

}  // namespace redline
