#include "render/passes/shadow_map.h"

#include <cmath>

namespace redline {

SunView sunView(Vec3f sun, Vec3f car_m, double heading_rad, float half_size_m, int map_px, float ahead_share) {
  const Mat4 view = lookAt(sun * 400.0f, {0, 0, 0}, {0, 1, 0});
  const Vec3f ahead{static_cast<float>(std::sin(heading_rad)), static_cast<float>(std::cos(heading_rad)), 0};
  Vec3f centre = transformPoint(view, car_m + ahead * (ahead_share * half_size_m));
  const float texel = 2.0f * half_size_m / static_cast<float>(map_px);
  centre.x = std::round(centre.x / texel) * texel;
  centre.y = std::round(centre.y / texel) * texel;
  const float hs = half_size_m;
  const Mat4 projection =
      orthographic(centre.x - hs, centre.x + hs, centre.y - hs, centre.y + hs, -centre.z - 300.0f, -centre.z + 300.0f);
  SunView out;
  out.view_projection = projection * view;
  out.to_map = translation({0.5f, 0.5f, 0.5f}) * scaling({0.5f, 0.5f, 0.5f}) * out.view_projection;
  return out;
}

ShadowMap::~ShadowMap() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &tex_);
}

void ShadowMap::ensure(int width_px, int height_px) {
  if (w_ == width_px && h_ == height_px) return;
  if (fbo_ == 0) glGenFramebuffers(1, &fbo_);
  if (tex_ == 0) glGenTextures(1, &tex_);
  glBindTexture(GL_TEXTURE_2D, tex_);
  // 16 bits: the sun's projection is orthographic, so depth is linear, and its 600 m in 65,536
  // steps is 9 mm. Half the bytes of 24 bits (stored in 32) to clear and to gather from: ten
  // alternating rounds at 1280×720 on llvmpipe, 2.7 % faster at the median, 8 of 10 rounds
  // faster. 372 pixels changed, under the car's tail, where 24 bits and the same polygon
  // offset (in depth steps) had left streaks of the car shadowing itself.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, width_px, height_px, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  // Outside the map is lit: the border is the far plane, which every compare passes.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1, 1, 1, 1};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, tex_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  w_ = width_px, h_ = height_px;
}

void ShadowMap::setFiltering(bool linear) const {
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
}

}  // namespace redline
