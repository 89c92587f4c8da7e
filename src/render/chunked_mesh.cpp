#include "render/chunked_mesh.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace redline {

namespace {

std::uint8_t toByte(float c) { return static_cast<std::uint8_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

void appendFlat(const std::vector<SceneVertex>& indexed, const std::vector<std::uint32_t>& indices,
                std::vector<SceneVertex>& out) {
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const SceneVertex& a = indexed[indices[t]];
    const SceneVertex& b = indexed[indices[t + 1]];
    const SceneVertex& c = indexed[indices[t + 2]];
    const Vec3f n = normalize(cross(Vec3f{b.x - a.x, b.y - a.y, b.z - a.z}, Vec3f{c.x - a.x, c.y - a.y, c.z - a.z}));
    const auto q = [](float v) { return static_cast<std::int8_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 127.0f)); };
    for (const SceneVertex* v : {&a, &b, &c}) {
      SceneVertex f = *v;
      f.nx = q(n.x), f.ny = q(n.y), f.nz = q(n.z), f.pad = 0;
      out.push_back(f);
    }
  }
}

ChunkedMesh buildChunkedMesh(const TriangleMesh& mesh, const ChunkSettings& settings) {
  // Triangles by cell; std::map so that the chunk order (and so the buffers) is the same run to run.
  std::map<std::pair<long, long>, std::vector<std::uint32_t>> cells;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    double cx = 0, cy = 0;
    for (std::uint32_t v : tri) cx += mesh.vertices[v].x, cy += mesh.vertices[v].y;
    const auto key = std::make_pair(static_cast<long>(std::floor(cx / 3.0 / settings.cell_m)),
                                    static_cast<long>(std::floor(cy / 3.0 / settings.cell_m)));
    cells[key].push_back(t);
  }

  ChunkedMesh out;
  out.triangles = mesh.triangles.size();
  std::vector<std::uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
  for (const auto& [key, tris] : cells) {
    // Each chunk gets its own copy of the vertices it uses, so that it can be simplified alone.
    std::vector<SceneVertex> verts;
    std::vector<std::uint32_t> local;
    local.reserve(tris.size() * 3);
    std::vector<std::uint32_t> used;
    Chunk chunk;
    for (std::uint32_t t : tris) {
      for (std::uint32_t v : mesh.triangles[t]) {
        if (remap[v] == UINT32_MAX) {
          remap[v] = static_cast<std::uint32_t>(verts.size());
          used.push_back(v);
          const Vec3& p = mesh.vertices[v];
          const std::array<float, 3> c =
              mesh.colours.empty() ? std::array<float, 3>{0.6f, 0.6f, 0.6f} : mesh.colours[v];
          verts.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z),
                           toByte(c[0]), toByte(c[1]), toByte(c[2]), 255, 0, 0, 0, 0});
          chunk.box.add(Vec3f{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
        }
        local.push_back(remap[v]);
      }
    }
    for (std::uint32_t v : used) remap[v] = UINT32_MAX;

    const float* positions = &verts[0].x;
    const std::size_t vertex_count = verts.size();
    const auto target = static_cast<std::size_t>(static_cast<float>(local.size()) * settings.lod_triangle_share) / 3 * 3;
    std::vector<std::uint32_t> coarse(local.size());
    const std::size_t coarse_count =
        meshopt_simplify(coarse.data(), local.data(), local.size(), positions, vertex_count,
                         sizeof(SceneVertex), std::max<std::size_t>(target, 3), settings.lod_error);
    coarse.resize(coarse_count);

    chunk.first = static_cast<std::uint32_t>(out.vertices.size());
    appendFlat(verts, local, out.vertices);
    chunk.count = static_cast<std::uint32_t>(out.vertices.size()) - chunk.first;
    chunk.lod_first = static_cast<std::uint32_t>(out.vertices.size());
    appendFlat(verts, coarse, out.vertices);
    chunk.lod_count = static_cast<std::uint32_t>(out.vertices.size()) - chunk.lod_first;
    out.chunks.push_back(chunk);
  }
  return out;
}

}  // namespace redline
