#pragma once
// The track's static geometry (road, walls, ground, city) cut into a grid of square chunks so
// that a frame draws only the chunks in view, and far chunks at a coarse level of detail: the
// base mesh simplified by meshoptimizer, without the detail mesh (the city's facades), which
// only near chunks draw. Built once on the CPU; the GPU buffer holds every chunk's two levels
// back to back.

#include <cstdint>
#include <vector>

#include "render/frustum.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

/// One vertex as the GPU reads it: position (m), RGB colour, the surface's material in the alpha
/// byte (surface_detail.h's SurfaceMaterial; 255 plain) and the unit normal in signed bytes.
/// Every triangle has its own three vertices, so that a chunk's levels are plain ranges and the
/// low preset can light per vertex (a software rasteriser's cost is in the fragments); the base
/// level's normals are shared across facets but for creases (smooth_normals.h), the facade
/// detail's and the coarse level's are the face's.
struct SceneVertex {
  float x, y, z;
  std::uint8_t r, g, b, a;
  std::int8_t nx, ny, nz, pad;
};

/// A unit vector's component as a normalised signed byte (GL_BYTE, normalised: v·127, rounded).
std::int8_t toSnorm(float v);
/// A colour channel in [0, 1] as a normalised unsigned byte (GL_UNSIGNED_BYTE: c·255, rounded,
/// clamped).
std::uint8_t toUnorm8(float c);

/// The triangles of `indices` (into `positions`) as flat-shaded vertices appended to `out`.
void appendFlat(const std::vector<SceneVertex>& indexed, const std::vector<std::uint32_t>& indices,
                std::vector<SceneVertex>& out);
/// The triangles of `indices` (into `indexed`) appended to `out` with the corner normals
/// `normals` holds for them: triangle i is `tris[i]` of the mesh those normals are of, its
/// corner k at normals[3·tris[i] + k] (smooth_normals.h).
void appendSmooth(const std::vector<SceneVertex>& indexed, const std::vector<std::uint32_t>& indices,
                  const std::vector<std::uint32_t>& tris, const std::vector<Vec3f>& normals,
                  std::vector<SceneVertex>& out);

struct ChunkSettings {
  double cell_m = 80;           ///< Grid pitch (m); a triangle goes to its centroid's cell.
  double near_detail_m = 50;    ///< Within this from the eye to the chunk's box: the detail mesh too.
  double detail_distance_m = 130;  ///< Within this: the far detail mesh (panes without frames).
  double lod_distance_m = 320;  ///< Beyond this from the eye to the chunk's box: the coarse level.
  /// meshopt_simplify target: this share of the triangles, within this error (share of the
  /// chunk's size). Buildings' boxes cannot lose triangles; terrain and long walls can.
  float lod_triangle_share = 0.25f;
  float lod_error = 0.02f;
  /// Side of the squares a chunk's content is boxed in for occlusion tests (Chunk::parts).
  double part_m = 20;
};

/// A chunk's vertices lie back to back: [far detail][base: casters, the rest][detail][coarse], so
/// that each level is one range.
struct Chunk {
  Aabb box;
  std::uint32_t first = 0;  ///< Full detail: first vertex in ChunkedMesh::vertices.
  std::uint32_t count = 0;  ///< The base and then the detail.
  std::uint32_t base_count = 0;  ///< The base alone: the first `base_count` of `count`.
  std::uint32_t caster_count = 0;  ///< The base's shadow casters: the first `caster_count`.
  std::uint32_t mid_first = 0;  ///< Middle distance: the far detail, then the base.
  std::uint32_t mid_count = 0;
  std::uint32_t lod_first = 0;  ///< Coarse level.
  std::uint32_t lod_count = 0;
  /// Tighter boxes round the same triangles, by part_m squares of the cell: every triangle of
  /// either level lies wholly inside one. An 80 m box reaches from the ground to its tallest
  /// building's roof, where a street's near buildings hide its parts one by one.
  std::vector<Aabb> parts;
};

struct ChunkedMesh {
  std::vector<SceneVertex> vertices;  ///< Three per triangle; each chunk's two levels back to back.
  std::vector<Chunk> chunks;
  std::size_t triangles = 0;  ///< Full detail (base and detail), all chunks.
};

/// `base` at every level (simplified at the coarse one), `detail` at full detail only and
/// `detail_far` (Track::visual_detail_far) at the middle distance. The first `base_casters`
/// triangles of `base` cast shadows (Track::visual_casters).
ChunkedMesh buildChunkedMesh(const TriangleMesh& base, const TriangleMesh& detail, const ChunkSettings& settings,
                             std::size_t base_casters = SIZE_MAX, const TriangleMesh& detail_far = {});

}  // namespace redline
