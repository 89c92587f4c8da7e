#include "assets/mesh_structure_check.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

namespace redline {

int xmlElementDepth(std::string_view xml) {
  int depth = 0, deepest = 0;
  std::size_t i = 0;
  const auto skipPast = [&](std::string_view end) {
    const std::size_t at = xml.find(end, i);
    i = at == std::string_view::npos ? xml.size() : at + end.size();
  };
  while ((i = xml.find('<', i)) != std::string_view::npos) {
    const std::string_view rest = xml.substr(i);
    if (rest.starts_with("<!--")) {
      skipPast("-->");
    } else if (rest.starts_with("<![CDATA[")) {
      skipPast("]]>");
    } else if (rest.starts_with("<?") || rest.starts_with("<!")) {
      skipPast(">");
    } else if (rest.starts_with("</")) {
      depth = std::max(0, depth - 1);
      skipPast(">");
    } else {
      // An open tag; "/>" closes it on the spot. A '>' inside an attribute's quotes does not end it.
      std::size_t j = i + 1;
      char quote = 0;
      for (; j < xml.size(); ++j) {
        const char c = xml[j];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      const bool self_closing = j < xml.size() && j > i + 1 && xml[j - 1] == '/';
      if (!self_closing) deepest = std::max(deepest, ++depth);
      i = j < xml.size() ? j + 1 : xml.size();
    }
  }
  return deepest;
}

Result<int> gltfNodeDepth(std::string_view gltf_json) {
  // nlohmann's parser recurses per nesting level of the JSON itself; a glTF's JSON is a few
  // levels deep (nodes are a flat array), so a document nested deeper is refused before parsing.
  int json_depth = 0, deepest_json = 0;
  bool in_string = false, escaped = false;
  for (const char c : gltf_json) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest_json = std::max(deepest_json, ++json_depth);
    } else if (c == ']' || c == '}') {
      --json_depth;
    }
  }
  if (deepest_json > kMaxMeshNodeDepth) return deepest_json;

  const nlohmann::json doc = nlohmann::json::parse(gltf_json.begin(), gltf_json.end(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return Error{"", 0, "", "glTF JSON", "text that is not JSON"};
  const auto nodes = doc.find("nodes");
  if (nodes == doc.end() || !nodes->is_array()) return 0;
  const std::size_t n = nodes->size();
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t i = 0; i < n; ++i) {
    const nlohmann::json& node = (*nodes)[i];
    if (!node.is_object()) continue;
    const auto c = node.find("children");
    if (c == node.end() || !c->is_array()) continue;
    for (const nlohmann::json& child : *c) {
      if (!child.is_number_unsigned() || child.get<std::uint64_t>() >= n) return -1;
      children[i].push_back(child.get<std::size_t>());
    }
  }
  // Longest path by depth-first search with an explicit stack (no recursion to overflow here
  // either); a node met again while still on the stack is a cycle.
  enum : std::uint8_t { kNew, kOnStack, kDone };
  std::vector<std::uint8_t> state(n, kNew);
  std::vector<int> height(n, 1);
  for (std::size_t root = 0; root < n; ++root) {
    if (state[root] != kNew) continue;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
    state[root] = kOnStack;
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      if (next < children[node].size()) {
        const std::size_t child = children[node][next++];
        if (state[child] == kOnStack) return -1;
        if (state[child] == kNew) {
          state[child] = kOnStack;
          stack.emplace_back(child, 0);
        }
        continue;
      }
      for (const std::size_t child : children[node]) height[node] = std::max(height[node], height[child] + 1);
      state[node] = kDone;
      stack.pop_back();
    }
  }
  return n == 0 ? 0 : *std::max_element(height.begin(), height.end());
}

Result<std::string_view> glbJsonChunk(std::string_view glb) {
  // glTF 2.0, section 4.4: a 12-byte header (magic "glTF", version, total length), then chunks
  // of (u32 length, u32 type, data); the first is the JSON chunk, type "JSON".
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int b = 3; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(glb[at + static_cast<std::size_t>(b)]);
    return v;
  };
  if (glb.size() < 20 || glb.substr(0, 4) != "glTF") return Error{"", 0, "", "a binary glTF (\"glTF\" header)", ""};
  const std::uint32_t length = u32(12);
  if (glb.substr(16, 4) != "JSON" || length > glb.size() - 20) {
    return Error{"", 0, "", "a binary glTF whose first chunk is its JSON", ""};
  }
  return glb.substr(20, length);
}

Result<bool> checkMeshStructure(const std::string& file, std::string_view extension, std::string_view bytes,
                                const Error& where) {
  Error e = where;
  const auto refuse = [&](std::string expected, std::string got) {
    e.expected = std::move(expected);
    e.got = "'" + file + "', " + std::move(got);
    return e;
  };
  const std::string limit = std::to_string(kMaxMeshNodeDepth);
  if (extension == ".dae") {
    const int depth = xmlElementDepth(bytes);
    if (depth > kMaxMeshNodeDepth) {
      return refuse("a Collada file nested at most " + limit + " elements deep", "nested " + std::to_string(depth));
    }
  } else if (extension == ".gltf" || extension == ".glb") {
    std::string_view json = bytes;
    if (extension == ".glb") {
      const Result<std::string_view> chunk = glbJsonChunk(bytes);
      if (!chunk) return refuse(chunk.error().expected, "which is not one");
      json = chunk.value();
    }
    const Result<int> depth = gltfNodeDepth(json);
    if (!depth) return refuse("a glTF file", "whose JSON does not parse");
    if (depth.value() < 0) return refuse("a glTF file whose nodes form a tree", "with a cycle or a missing child");
    if (depth.value() > kMaxMeshNodeDepth) {
      return refuse("a glTF file nested at most " + limit + " nodes deep", "nested " + std::to_string(depth.value()));
    }
  }
  return true;
}

}  // namespace redline
