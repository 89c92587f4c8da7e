#pragma once
// What the player (tuning panel's effect checkboxes) or `redline render --naive` switches.

#include <cstddef>

namespace redline {

struct RenderSettings {
  bool shadows = true;          ///< Sun shadow map near the car.
  bool msaa = true;             ///< 4× multisampled scene, resolved to the window.
  bool fog = true;              ///< Distance haze towards the sky colour.
  /// Everything at full detail with no culling (the comparison of `redline render --naive`).
  bool naive = false;
  int shadow_map_px = 1024;     ///< Shadow map side (texels).
  float shadow_half_size_m = 45;  ///< Half the side of the square the shadow map covers (m).
  int msaa_samples = 4;
};

struct FrameStats {
  std::size_t triangles_drawn = 0;  ///< Scene pass and shadow pass together.
  int draw_calls = 0;
};

}  // namespace redline
