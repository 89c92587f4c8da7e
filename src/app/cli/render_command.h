#pragma once
// `redline render`: frames of the default scene (the car at speed on the track, AI driving)
// drawn offscreen, the last one written as a PNG, with the frame-time figures of shared/CLI.md.

#include <string>

#include "app/cli/common_options.h"
#include "render/render_settings.h"

namespace redline {

struct RenderOptions {
  std::string out;            ///< --out F.png
  int frames = 120;           ///< --frames N
  int width = 1280, height = 720;
  std::string camera = "chase";
  bool naive = false;         ///< --naive: no culling, no level of detail.
  bool hud = true;            ///< --no-hud draws the scene alone.
  bool shadows = true;        ///< --no-shadows
  bool antialias = true;      ///< --no-aa
  bool mirror = false;        ///< --mirror
  bool occlusion = true;      ///< --no-occlusion
  bool smooth_sky = false;    ///< --smooth-sky: the smoothing pass over the whole screen.
  double warmup_s = 3.0;      ///< --warmup-s: the AI's lap driven (s) before the first frame.
  int submit_parts = RenderSettings{}.submit_parts;  ///< --submit-parts: RenderSettings::submit_parts.
  bool shader_smoothing = false;  ///< --shader-smoothing: RenderSettings::cpu_smoothing off.
  std::string quality = "auto";   ///< --quality auto|low|medium|high|ultra (render/quality_preset.h).
  /// --render-scale 0.25..1 (render/render_scale.h); empty: the preset's.
  std::string render_scale;
  double upscale_sharpness = -1;  ///< --upscale-sharpness 0..1: RenderSettings::upscale_sharpness; < 0: its default.
  std::string time_of_day = "noon";  ///< --time-of-day morning|noon|evening (render/time_of_day.h).
  double view_distance_m = 0;     ///< --view-distance-m: RenderSettings::view_distance_m.
  double view_bearing_deg = 90;   ///< --view-bearing-deg: RenderSettings::view_bearing_deg.
};

int runRenderCommand(const RenderOptions& render, const CommonOptions& options);

}  // namespace redline
