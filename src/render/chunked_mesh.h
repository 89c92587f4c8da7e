#pragma once
// The track's static geometry (road, walls, ground, city) cut into a grid of square chunks so
// that a frame draws only the chunks in view, each in one draw call, and far chunks at a coarse
// level of detail. Built once on the CPU; the GPU buffers hold every chunk's vertices and both
// index lists back to back.

#include <cstdint>
#include <vector>

#include "render/frustum.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

/// One vertex as the GPU reads it: position (m) and RGB colour. No normal: the shader takes the
/// face normal from the screen-space derivatives of the position (flat shading for free).
struct SceneVertex {
  float x, y, z;
  std::uint8_t r, g, b, a;
};

struct ChunkSettings {
  double cell_m = 160;          ///< Grid pitch (m); a triangle goes to its centroid's cell.
  double lod_distance_m = 320;  ///< Beyond this from the eye to the chunk's box: the coarse level.
  /// meshopt_simplify target: this share of the triangles, within this error (share of the
  /// chunk's size). Buildings' boxes cannot lose triangles; terrain and long walls can.
  float lod_triangle_share = 0.25f;
  float lod_error = 0.02f;
};

struct Chunk {
  Aabb box;
  std::uint32_t first_index = 0;  ///< Full detail: into ChunkedMesh::indices.
  std::uint32_t index_count = 0;
  std::uint32_t lod_first_index = 0;  ///< Coarse level.
  std::uint32_t lod_index_count = 0;
};

struct ChunkedMesh {
  std::vector<SceneVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<Chunk> chunks;
  std::size_t triangles = 0;  ///< Full detail, all chunks.
};

ChunkedMesh buildChunkedMesh(const TriangleMesh& mesh, const ChunkSettings& settings);

}  // namespace redline
