#pragma once
// The shadow pass's target and the sun's view of it. Input: the sun's direction and the car's
// place. Output: a square depth map (GL_DEPTH_COMPONENT16, a compare texture) seen from the sun
// over `half_size_m` either side of a point ahead of the car, and the matrices the opaque pass
// reads it through. The renderer draws the casters into it (renderer.cpp, shadow pass).

#include <epoxy/gl.h>

#include "render/mat4.h"

namespace redline {

struct SunView {
  Mat4 view_projection;  ///< World to the sun's clip space.
  Mat4 to_map;           ///< World to the map's texture space (clip −1..1 to 0..1): u_light.
};

/// The sun's orthographic view of a square ahead of `car_m` (heading `heading_rad`, 0 = +y),
/// its centre snapped to whole texels of a `map_px` map, so that the shadows' edges do not crawl
/// as the car moves; ±300 m deep along the sun. `ahead_share`: how far ahead of the car the
/// square's centre lies, in half sides (0: round the car itself, the car cascade's).
SunView sunView(Vec3f sun, Vec3f car_m, double heading_rad, float half_size_m, int map_px, float ahead_share = 0.6f);

class ShadowMap {
 public:
  ShadowMap() = default;
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  /// (Re)makes the map where its size changed: `width_px` × `height_px` (low's near map with the
  /// car's square beside it is twice as wide as high).
  void ensure(int width_px, int height_px);
  void ensure(int map_px) { ensure(map_px, map_px); }
  /// Linear: each tap a bilinear compare (a 2×2 percentage-closer filter; per-fragment presets).
  /// Nearest: one texel a tap (low: llvmpipe gathers four texels for the bilinear compare, 10 ms
  /// more a frame at 1280×720).
  void setFiltering(bool linear) const;
  [[nodiscard]] GLuint framebuffer() const { return fbo_; }
  [[nodiscard]] GLuint texture() const { return tex_; }

 private:
  GLuint fbo_ = 0, tex_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace redline
