#pragma once
// The vertex layout of SceneVertex (render/chunked_mesh.h) for the bound vertex array: position
// at location 0 (3 floats), colour and material tag at 1 (4 normalised unsigned bytes), normal
// at 2 (3 normalised signed bytes). Every program that draws scene vertices (lit_per_vertex,
// pbr, shadow, and the scenery's instanced ones) reads these three locations.

namespace redline {

void setSceneVertexAttributes();

}  // namespace redline
