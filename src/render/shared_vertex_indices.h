#pragma once
// Indices for the scene's flat-shaded vertex array (chunked_mesh.h): index i names vertex i, or
// an earlier vertex identical to it byte for byte within a short window before it. The array
// holds three vertices for every triangle, and a quad's two triangles repeat two of its corners
// with the same position, colour and normal: drawn with these indices, in the same ranges as the
// array, the rasteriser shades each such corner once (its post-transform cache, on a GPU or in
// llvmpipe's vertex splitter) and draws the same triangles in the same order, so the same pixels.
// A window, not the whole array: the cache only sees indices drawn close together.

#include <cstdint>
#include <span>
#include <vector>

#include "render/chunked_mesh.h"

namespace redline {

/// One index for each of `vertices`: the earliest vertex equal to it reached through equal
/// vertices each at most `window` before the last (so a run of one corner names its first).
std::vector<std::uint32_t> sharedVertexIndices(std::span<const SceneVertex> vertices, int window = 6);

/// One index for each of `vertices`: the first vertex anywhere equal to it. For a mesh with smooth
/// normals (the car's, smooth_normals.h), whose corners each several triangles share, in an order
/// where those triangles lie near one another.
std::vector<std::uint32_t> sharedVertexIndicesAnywhere(std::span<const SceneVertex> vertices);

}  // namespace redline
