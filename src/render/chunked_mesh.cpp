#include "render/chunked_mesh.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "render/smooth_normals.h"
#include "render/surface_detail.h"

namespace redline {

namespace {

// Triangle a, b, c with its face's unit normal in signed bytes on all three corners.
void appendFlatTriangle(const SceneVertex& a, const SceneVertex& b, const SceneVertex& c,
                        std::vector<SceneVertex>& out) {
  const Vec3f n = normalize(cross(Vec3f{b.x - a.x, b.y - a.y, b.z - a.z}, Vec3f{c.x - a.x, c.y - a.y, c.z - a.z}));
  for (const SceneVertex* v : {&a, &b, &c}) {
    SceneVertex f = *v;
    f.nx = toSnorm(n.x), f.ny = toSnorm(n.y), f.nz = toSnorm(n.z), f.pad = 0;
    out.push_back(f);
  }
}

}  // namespace

std::int8_t toSnorm(float v) { return static_cast<std::int8_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 127.0f)); }
std::uint8_t toUnorm8(float c) { return static_cast<std::uint8_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f); }

void appendFlat(const std::vector<SceneVertex>& indexed, const std::vector<std::uint32_t>& indices,
                std::vector<SceneVertex>& out) {
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    appendFlatTriangle(indexed[indices[t]], indexed[indices[t + 1]], indexed[indices[t + 2]], out);
  }
}

void appendSmooth(const std::vector<SceneVertex>& indexed, const std::vector<std::uint32_t>& indices,
                  const std::vector<std::uint32_t>& tris, const std::vector<Vec3f>& normals,
                  std::vector<SceneVertex>& out) {
  for (std::size_t i = 0; 3 * i + 2 < indices.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      SceneVertex v = indexed[indices[3 * i + k]];
      const Vec3f& n = normals[3 * static_cast<std::size_t>(tris[i]) + k];
      v.nx = toSnorm(n.x), v.ny = toSnorm(n.y), v.nz = toSnorm(n.z), v.pad = 0;
      out.push_back(v);
    }
  }
}

namespace {

using CellKey = std::pair<long, long>;

// Triangles by the cell their centroid falls in; std::map so that the chunk order (and so the
// buffers) is the same run to run.
std::map<CellKey, std::vector<std::uint32_t>> byCell(const TriangleMesh& mesh, double cell_m) {
  std::map<CellKey, std::vector<std::uint32_t>> cells;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    double cx = 0, cy = 0;
    for (std::uint32_t v : mesh.triangles[t]) cx += mesh.vertices[v].x, cy += mesh.vertices[v].y;
    cells[{static_cast<long>(std::floor(cx / 3.0 / cell_m)), static_cast<long>(std::floor(cy / 3.0 / cell_m))}]
        .push_back(t);
  }
  return cells;
}

// The triangles `tris` of `mesh` with their own copy of the vertices they use (so that a chunk
// can be simplified alone), growing `box` round them.
struct LocalMesh {
  std::vector<SceneVertex> vertices;
  std::vector<std::uint32_t> indices;
};

LocalMesh localMesh(const TriangleMesh& mesh, const std::vector<std::uint32_t>& tris, Aabb& box,
                    std::vector<std::uint32_t>& remap) {
  LocalMesh out;
  out.indices.reserve(tris.size() * 3);
  std::vector<std::uint32_t> used;
  for (std::uint32_t t : tris) {
    for (std::uint32_t v : mesh.triangles[t]) {
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<std::uint32_t>(out.vertices.size());
        used.push_back(v);
        const Vec3& p = mesh.vertices[v];
        const VertexColour c = mesh.colours.empty() ? VertexColour{0.6f, 0.6f, 0.6f} : mesh.colours[v];
        const Vec3f f{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
        out.vertices.push_back({f.x, f.y, f.z, toUnorm8(c[0]), toUnorm8(c[1]), toUnorm8(c[2]),
                                 static_cast<std::uint8_t>(surfaceMaterial(c)), 0, 0, 0, 0});
        box.add(f);
      }
      out.indices.push_back(remap[v]);
    }
  }
  for (std::uint32_t v : used) remap[v] = UINT32_MAX;
  return out;
}

// The triangles `tris` of `mesh` as flat-shaded vertices appended to `out`, straight from the
// mesh (the detail is never simplified, so it needs no local copy), growing `box` round them.
void appendFlatFrom(const TriangleMesh& mesh, const std::vector<std::uint32_t>& tris, Aabb& box,
                    std::vector<SceneVertex>& out) {
  SceneVertex corners[3];
  for (std::uint32_t t : tris) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.triangles[t][k];
      const Vec3& p = mesh.vertices[v];
      const VertexColour c = mesh.colours.empty() ? VertexColour{0.6f, 0.6f, 0.6f} : mesh.colours[v];
      const Vec3f f{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
      corners[k] = {f.x, f.y, f.z, toUnorm8(c[0]), toUnorm8(c[1]), toUnorm8(c[2]),
                                 static_cast<std::uint8_t>(surfaceMaterial(c)), 0, 0, 0, 0};
      box.add(f);
    }
    appendFlatTriangle(corners[0], corners[1], corners[2], out);
  }
}

// Each triangle from `first` on grows the box of the part_m square its centroid falls in
// (clamped into the cell: a coarse triangle's centroid may stray just outside it).
std::vector<Aabb> partBoxes(const std::vector<SceneVertex>& vertices, std::size_t first, const CellKey& key,
                            const ChunkSettings& settings) {
  const int n = std::max(1, static_cast<int>(std::lround(settings.cell_m / settings.part_m)));
  const double part = settings.cell_m / n;
  const double x0 = static_cast<double>(key.first) * settings.cell_m;
  const double y0 = static_cast<double>(key.second) * settings.cell_m;
  std::vector<Aabb> grid(static_cast<std::size_t>(n * n));
  std::vector<bool> used(grid.size(), false);
  for (std::size_t v = first; v + 2 < vertices.size(); v += 3) {
    const SceneVertex* t = &vertices[v];
    const double cx = (t[0].x + t[1].x + t[2].x) / 3.0, cy = (t[0].y + t[1].y + t[2].y) / 3.0;
    const int i = std::clamp(static_cast<int>(std::floor((cx - x0) / part)), 0, n - 1);
    const int j = std::clamp(static_cast<int>(std::floor((cy - y0) / part)), 0, n - 1);
    const auto k = static_cast<std::size_t>(j * n + i);
    for (int c = 0; c < 3; ++c) grid[k].add({t[c].x, t[c].y, t[c].z});
    used[k] = true;
  }
  std::vector<Aabb> parts;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (used[k]) parts.push_back(grid[k]);
  }
  return parts;
}

}  // namespace

ChunkedMesh buildChunkedMesh(const TriangleMesh& base, const TriangleMesh& detail, const ChunkSettings& settings,
                             std::size_t base_casters, const TriangleMesh& detail_far) {
  const auto base_cells = byCell(base, settings.cell_m);
  const auto detail_cells = byCell(detail, settings.cell_m);
  const auto far_cells = byCell(detail_far, settings.cell_m);
  std::vector<CellKey> keys;
  for (const auto* cells : {&base_cells, &detail_cells, &far_cells}) {
    for (const auto& [key, tris] : *cells) keys.push_back(key);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  // The base (road, walls, terrain, the buildings' shells) with normals shared across its facets
  // but for its creases; the facade detail's small boxes stay flat.
  const std::vector<Vec3f> base_normals = creaseNormals(base);
  ChunkedMesh out;
  out.triangles = base.triangles.size() + detail.triangles.size();  // Full detail.
  std::vector<std::uint32_t> base_remap(base.vertices.size(), UINT32_MAX);
  const std::vector<std::uint32_t> none;
  // Three vertices a triangle at full detail, and the coarse level at most as many again as the base.
  out.vertices.reserve(3 * (2 * base.triangles.size() + detail.triangles.size() + detail_far.triangles.size()));
  for (const CellKey& key : keys) {
    Chunk chunk;
    const auto b = base_cells.find(key);
    const auto d = detail_cells.find(key);
    const auto f = far_cells.find(key);
    const LocalMesh near = localMesh(base, b == base_cells.end() ? none : b->second, chunk.box, base_remap);

    std::vector<std::uint32_t> coarse(near.indices.size());
    if (!near.indices.empty()) {
      const auto target =
          static_cast<std::size_t>(static_cast<float>(near.indices.size()) * settings.lod_triangle_share) / 3 * 3;
      coarse.resize(meshopt_simplify(coarse.data(), near.indices.data(), near.indices.size(), &near.vertices[0].x,
                                     near.vertices.size(), sizeof(SceneVertex), std::max<std::size_t>(target, 3),
                                     settings.lod_error));
    }

    chunk.mid_first = static_cast<std::uint32_t>(out.vertices.size());
    appendFlatFrom(detail_far, f == far_cells.end() ? none : f->second, chunk.box, out.vertices);
    chunk.first = static_cast<std::uint32_t>(out.vertices.size());
    appendSmooth(near.vertices, near.indices, b == base_cells.end() ? none : b->second, base_normals, out.vertices);
    chunk.base_count = static_cast<std::uint32_t>(out.vertices.size()) - chunk.first;
    chunk.mid_count = static_cast<std::uint32_t>(out.vertices.size()) - chunk.mid_first;
    // A cell's triangles keep their order in the mesh, so its casters come first.
    if (b != base_cells.end()) {
      const auto casters = std::count_if(b->second.begin(), b->second.end(), [&](std::uint32_t t) { return t < base_casters; });
      chunk.caster_count = static_cast<std::uint32_t>(3 * casters);
    }
    appendFlatFrom(detail, d == detail_cells.end() ? none : d->second, chunk.box, out.vertices);
    chunk.count = static_cast<std::uint32_t>(out.vertices.size()) - chunk.first;
    chunk.lod_first = static_cast<std::uint32_t>(out.vertices.size());
    appendFlat(near.vertices, coarse, out.vertices);
    chunk.lod_count = static_cast<std::uint32_t>(out.vertices.size()) - chunk.lod_first;
    chunk.parts = partBoxes(out.vertices, chunk.mid_first, key, settings);
    out.chunks.push_back(chunk);
  }
  return out;
}

}  // namespace redline
