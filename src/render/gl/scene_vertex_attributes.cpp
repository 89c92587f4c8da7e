#include "render/gl/scene_vertex_attributes.h"

#include <epoxy/gl.h>

#include <cstddef>

#include "render/chunked_mesh.h"

namespace redline {

void setSceneVertexAttributes() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(SceneVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(SceneVertex),
                        reinterpret_cast<const void*>(offsetof(SceneVertex, r)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_BYTE, GL_TRUE, sizeof(SceneVertex),
                        reinterpret_cast<const void*>(offsetof(SceneVertex, nx)));
}

}  // namespace redline
