#include "render/quality_preset.h"

#include <array>
#include <stdexcept>
#include <utility>

namespace redline {

namespace {

constexpr std::array<std::pair<QualityPreset, const char*>, 5> kNames{{
    {QualityPreset::Auto, "auto"},
    {QualityPreset::Low, "low"},
    {QualityPreset::Medium, "medium"},
    {QualityPreset::High, "high"},
    {QualityPreset::Ultra, "ultra"},
}};

}  // namespace

std::optional<QualityPreset> parseQualityPreset(std::string_view name) {
  for (const auto& [preset, n] : kNames) {
    if (name == n) return preset;
  }
  return std::nullopt;
}

const char* qualityPresetName(QualityPreset preset) {
  for (const auto& [p, n] : kNames) {
    if (p == preset) return n;
  }
  return "?";
}

bool softwareRasteriser(std::string_view gl_renderer) {
  return gl_renderer.find("llvmpipe") != std::string_view::npos || gl_renderer.find("softpipe") != std::string_view::npos ||
         gl_renderer.find("swrast") != std::string_view::npos ||
         gl_renderer.find("Software Rasterizer") != std::string_view::npos;
}

QualityPreset resolveQualityFor(QualityPreset preset, bool software_rasteriser) {
  if (preset != QualityPreset::Auto) return preset;
  return software_rasteriser ? QualityPreset::Low : QualityPreset::High;
}

QualityPreset resolveQuality(QualityPreset preset, std::string_view gl_renderer) {
  return resolveQualityFor(preset, softwareRasteriser(gl_renderer));
}

// Each preset is the one below it with more: medium ⊂ high ⊂ ultra (quality_preset.h).
RenderSettings renderSettingsFor(QualityPreset resolved) {
  if (resolved == QualityPreset::Auto) {
    throw std::invalid_argument("renderSettingsFor: QualityPreset::Auto must be resolved first (resolveQuality)");
  }
  RenderSettings s;  // RenderSettings' defaults are the low preset, but for its render scale.
  s.quality = resolved;
  if (resolved == QualityPreset::Low) {
    s.render_scale = kLowRenderScale;
    return s;
  }
  s.lighting = Lighting::PerFragment;
  s.scenery_density = 1.0f;
  s.scenery_distance_m = 1500;
  s.scenery_props_distance_m = 1200;
  s.shadow_taps = 1;  // One bilinear compare: a 2×2 percentage-closer filter.
  s.shadow_map_px = 2048;
  if (resolved == QualityPreset::Medium) return s;
  s.msaa_samples = 4;
  s.shadow_taps = 9;
  s.contact_shadow = true;
  s.shadow_cascades = 2;
  s.car_clear_coat = true;
  if (resolved == QualityPreset::High) return s;
  s.shadow_taps = 16;
  s.shadow_map_px = 4096;
  s.shadow_half_size_m = 90;
  return s;
}

}  // namespace redline
