#include "render/shared_vertex_indices.h"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <unordered_map>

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

std::vector<std::uint32_t> sharedVertexIndicesAnywhere(std::span<const SceneVertex> vertices) {
  std::vector<std::uint32_t> indices(vertices.size());
  // Keyed by the vertex's bytes (SceneVertex has no padding: 3 floats and 8 bytes).
  static_assert(sizeof(SceneVertex) == 20);
  std::unordered_map<std::string_view, std::uint32_t> first;
  first.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::string_view bytes(reinterpret_cast<const char*>(&vertices[i]), sizeof(SceneVertex));
    indices[i] = first.try_emplace(bytes, static_cast<std::uint32_t>(i)).first->second;
  }
  return indices;
}

}  // namespace redline
