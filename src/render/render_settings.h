#pragma once
// What the quality preset (quality_preset.h), the player (tuning panel's effect checkboxes) or
// `redline render --naive` switches. The defaults are the low preset.

#include <cstddef>

#include "render/time_of_day.h"

namespace redline {

enum class QualityPreset { Auto, Low, Medium, High, Ultra };

/// PerVertex: flat triangles lit per vertex in display colours, the sky a clear (low).
/// PerFragment: the light per fragment in linear HDR, the sky pass, tone mapping to sRGB.
enum class Lighting { PerVertex, PerFragment };

/// A rectangle of the render target in pixels, x right and y down from the target's top-left
/// corner (the window's and the HUD's coordinates); w or h 0: the whole target.
struct ViewportPx {
  int x = 0, y = 0, w = 0, h = 0;
};

struct RenderSettings {
  QualityPreset quality = QualityPreset::Low;  ///< The preset these came from (resolved).
  Lighting lighting = Lighting::PerVertex;
  /// Multisampled scene target (0: none): 4 on high and ultra. Not on a software rasteriser's
  /// low preset: on llvmpipe 2× or 4× took a frame from 23 ms to 105 ms at 1280×720.
  int msaa_samples = 0;
  /// Per-fragment lighting's shadow taps, each a bilinear compare (a 2×2 percentage-closer
  /// filter): 1, 9 (3×3) or 16 (Poisson disc). Per-vertex lighting always takes one nearest tap.
  int shadow_taps = 1;
  bool clouds = true;           ///< The sky pass's cloud layer (per-fragment lighting).
  /// Procedural surface detail on asphalt, grass and concrete (surface_detail.h; per-fragment).
  bool surface_detail = true;
  float exposure = 1.0f;        ///< Tone mapping's exposure (linear scale before ACES).
  bool shadows = true;          ///< Sun shadow map near the car.
  /// Edge smoothing: with msaa_samples, the multisampled target; without, a post pass (FXAA-like,
  /// data/shaders/fxaa.frag) over the scene drawn to a texture. Multisampling was the first
  /// choice, but on Mesa's llvmpipe 2× or 4× MSAA took a frame from 23 ms to 105 ms at
  /// 1280×720; the post pass costs 7 to 8.5 ms there.
  bool antialias = true;
  /// The smoothing pass only below the skyline (skyline.h), the sky above cleared: the same
  /// pixels. Off to check that or time it (`redline render --smooth-sky`).
  bool sky_clear = true;
  /// On a software rasteriser (llvmpipe), the smoothing pass on the CPU over the scene read back
  /// (smoothing_filter.h), then copied to the screen: the same pixels to within rounding, at a
  /// fraction of the shader's cost there. Off: the shader everywhere (`redline render
  /// --shader-smoothing`). A GPU always runs the shader.
  bool cpu_smoothing = true;
  bool fog = true;              ///< Distance haze towards the sky colour.
  /// A rear-view mirror at the top of the screen: the scene again from the roof, looking back,
  /// without the facade detail (the report dropped it for frame rate; here it is an option).
  bool mirror = false;
  /// Leave out the chunks hidden behind the city's buildings (occlusion_culler.h). Off only to
  /// measure what it saves (`redline render --no-occlusion`): it changes no pixel.
  bool occlusion = true;
  /// Everything at full detail with no culling (the comparison of `redline render --naive`).
  bool naive = false;
  /// On a software rasteriser's low preset only (render/software/; one submission elsewhere):
  /// the scene pass is handed to the rasteriser in this many runs, each flushed once set up, so
  /// that a software rasteriser's threads shade the first while this thread sets up the next
  /// (`redline render --submit-parts`; 1 flushes once, at the end; `--naive` always does). On
  /// llvmpipe at 1280×720 on two cores, 8 runs against 1 took the slow frames' time (p95) from
  /// 23.5 to 21.4 ms and the median from 18.1 to 17.7 (medians of five alternating runs).
  int submit_parts = 8;
  int shadow_map_px = 1024;     ///< Shadow map side (texels).
  /// Per-fragment lighting: 2 adds a second map (a cascade) four times as wide round the first, so
  /// that shadows reach past the near square, coarser (high, ultra); 1: the near map only.
  int shadow_cascades = 1;
  float shadow_half_size_m = 45;  ///< Half the side of the square the shadow map covers (m).
  /// Per-vertex lighting (low): a third map, of shadow_map_px texels over a square this wide either
  /// side of the player's car (m; 0: none), read instead of the near map inside it. Low's one
  /// nearest tap over the near map's 90 m / 1024 = 8.8 cm texels drew the car's shadow (and the
  /// roof's on the fascia) as 10-pixel stairs from the chase camera; over 2 × 4 m the texels are
  /// 7.8 mm, about a pixel 6 m away at 1280×720 (2·6·tan 30° / 1280 = 5.4 mm), which the edge blend
  /// then smooths. 4 m: the car's half length (2.2 m) and its roof's shadow thrown 0.7 m per metre
  /// of height by this sun, with room over.
  /// Below render scale 1 the square has that share of shadow_map_px a side, its texels as
  /// coarse as the scene's pixels (renderer.cpp).
  float car_shadow_half_size_m = 4;
  /// Tyre smoke and skid marks (passes/effects_emit.h, effects_pass.h).
  bool effects = true;
  /// A soft dark blob under each car, the sky's light its floor keeps off the road (high, ultra).
  bool contact_shadow = false;
  /// Where the sun stands (time_of_day.h): settings.toml's display.time_of_day, --time-of-day.
  TimeOfDay time_of_day = TimeOfDay::Noon;
  /// The 3-D scene drawn at this fraction of the viewport's width and of its height, then scaled
  /// up to it by passes/upscale_pass.h with the HUD drawn after at the window's own pixels
  /// (render/render_scale.h: from 0.25 to 1; 1, no offscreen target and no upscale). The low
  /// preset's is below 1 (quality_preset.cpp says why); the others' 1.
  float render_scale = 1.0f;
  /// The upscale's contrast-adaptive sharpening, 0 (bilinear alone) to 1 (data/shaders/upscale.frag).
  float upscale_sharpness = 0.5f;
  /// Where in the target the frame goes (split screen, app/game/split_layout.h): the frame is
  /// drawn at the viewport's size and aspect, every pass as for a window that size; empty: the
  /// whole target.
  ViewportPx viewport;
  /// The share of the circuit's trees and bushes drawn (passes/scenery_pass.h): low draws a
  /// third, an even thinning, for llvmpipe's frame rate.
  float scenery_density = 0.35f;
  /// The circuit's dressing (barriers, stands, boards) farther than this is not drawn (m).
  float scenery_distance_m = 600;
  /// Trees and bushes farther than this are not drawn (m): on low a tree at 300 m is a few
  /// pixels that llvmpipe would transform for nothing.
  float scenery_props_distance_m = 300;
  /// The car's paint with a clear coat reflecting the sky (pbr.frag's u_clearcoat; high, ultra).
  bool car_clear_coat = false;
  /// A camera round the car to look at it (`redline render --view-distance-m`), in place of the
  /// mode's: this far from its centre (m; 0: off), at this bearing from its heading (0 behind,
  /// 90 on its right), 0.25 of the distance up, looking at it.
  float view_distance_m = 0;
  float view_bearing_deg = 90;
};

struct FrameStats {
  std::size_t triangles_drawn = 0;  ///< Scene pass and shadow pass together.
  int draw_calls = 0;
  int ghosts_drawn = 0;              ///< Ghost cars drawn (ghost_car.h).
  int chunks_hidden = 0;             ///< Opaque pass: chunks in the frustum left out as hidden.
  bool smoothed_on_cpu = false;      ///< The smoothing pass ran on the CPU (smoothing_filter.h).
  /// GPU time of the newest frame whose timer queries have arrived (gl/gpu_timer.h), a frame or
  /// two behind; negative where the driver has no timer queries or none has arrived yet.
  double gpu_ms = -1;
  int gl_errors = 0;                 ///< glGetError's queue at the frame's end (gl/debug_output.h).
  std::size_t triangles_shadow = 0;  ///< The shadow pass's share of triangles_drawn (every map).
  std::size_t car_triangles_shadow = 0;  ///< The cars' share of triangles_shadow (car_lights.h's carShadowLevel).
  /// The size the frame's passes drew at (render_scale.h): the viewport's at render scale 1; with
  /// measuring on (Renderer::setMeasuring), read back from the scene target's texture.
  int scene_width_px = 0, scene_height_px = 0;
};

}  // namespace redline
