#include "render/passes/upscale_pass.h"

#include <algorithm>

#include "render/gl/shader_library.h"

namespace redline {

int UpscalePass::run(GLuint scene_fbo, GLuint scene_texture, int scene_w, int scene_h, GLuint window, ViewportPx to,
                     float sharpness, GLuint empty_vao) {
  glDisable(GL_DEPTH_TEST);
  if (sharpness <= 0.0f) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, window);
    glBlitFramebuffer(0, 0, scene_w, scene_h, to.x, to.y, to.x + to.w, to.y + to.h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, window);
    return 1;
  }
  if (!program_) program_ = std::make_unique<Program>(programRecipe(ProgramId::Upscale));
  glBindFramebuffer(GL_FRAMEBUFFER, window);
  glViewport(to.x, to.y, to.w, to.h);
  Program& p = *program_;
  p.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, scene_texture);
  glUniform1i(p.uniform("u_scene"), 0);
  glUniform2f(p.uniform("u_origin_px"), static_cast<float>(to.x), static_cast<float>(to.y));
  glUniform2f(p.uniform("u_size_px"), static_cast<float>(to.w), static_cast<float>(to.h));
  glUniform2f(p.uniform("u_texel"), 1.0f / static_cast<float>(scene_w), 1.0f / static_cast<float>(scene_h));
  // CAS's lobe at full amplitude: −1/8 (gentle) at sharpness 0 to −1/5 (the strongest) at 1.
  const float k = std::clamp(sharpness, 0.0f, 1.0f);
  glUniform1f(p.uniform("u_peak"), -1.0f / (8.0f + (5.0f - 8.0f) * k));
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  return 1;
}

}  // namespace redline
