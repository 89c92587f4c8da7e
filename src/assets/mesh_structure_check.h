#pragma once
// What is checked of a mesh file before assimp reads it. assimp builds its node tree by recursion
// in both its glTF and its Collada readers, one or more stack frames a level: a file with a chain
// of 20 000 nested nodes (a few hundred kilobytes) overflows an 8 MiB stack inside ReadFile and
// kills the game. The depth is cheap to measure without building anything, so it is measured
// first and a file deeper than any tool writes is refused with an Error.

#include <cstddef>
#include <string>
#include <string_view>

#include "core/error.h"

namespace redline {

/// Deeper than any modelling tool nests a scene (Blender's exports of rigged characters reach a
/// few dozen levels), far shallower than what overflows the importer's stack.
inline constexpr int kMaxMeshNodeDepth = 256;

/// The deepest nesting of elements in an XML document (Collada), counting each open tag that is
/// not closed on the spot; comments, processing instructions and CDATA are skipped.
int xmlElementDepth(std::string_view xml);

/// The deepest chain of nodes through glTF's "children" arrays from any node, or -1 when the
/// children form a cycle or name a node that does not exist (assimp would recurse for ever, or
/// read past its array). `gltf_json` is the .gltf text or a .glb's JSON chunk. An Error when it
/// is not JSON.
Result<int> gltfNodeDepth(std::string_view gltf_json);

/// The JSON chunk of a binary glTF (.glb), or an Error when the header or chunk is malformed.
Result<std::string_view> glbJsonChunk(std::string_view glb);

/// Checks `bytes`, the contents of `file`, for what the importer cannot survive, by its extension
/// (.gltf, .glb, .dae; other formats have no nesting to check). `where` names the spec and key.
Result<bool> checkMeshStructure(const std::string& file, std::string_view extension, std::string_view bytes,
                                const Error& where);

}  // namespace redline
