#include "render/shared_vertex_indices.h"

#include <algorithm>
#include <cstring>

namespace redline {

std::vector<std::uint32_t> sharedVertexIndices(std::span<const SceneVertex> vertices, int window) {
  std::vector<std::uint32_t> indices(vertices.size());
  const auto reach = static_cast<std::size_t>(std::max(window, 0));
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    indices[i] = static_cast<std::uint32_t>(i);
    // The nearest equal vertex before this one; it names its own earliest already.
    for (std::size_t back = 1; back <= reach && back <= i; ++back) {
      if (std::memcmp(&vertices[i], &vertices[i - back], sizeof(SceneVertex)) == 0) {
        indices[i] = indices[i - back];
        break;
      }
    }
  }
  return indices;
}

}  // namespace redline
