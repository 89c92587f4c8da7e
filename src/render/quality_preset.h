#pragma once
// The look's quality presets. One pipeline (renderer.h) with options; a preset is only a choice of
// those options (RenderSettings), so that the player's effect switches still apply on top.
//
//   low     the software rasteriser's renderer: flat triangles lit per vertex, one shadow tap,
//           the flat sky by a clear, the edge blend (on the CPU there), the scene flushed to the
//           rasteriser in runs (render/software/, only on a software rasteriser);
//   medium  per-fragment light in linear HDR (Lambert + GGX, the sky's ambient, aerial
//           perspective), tone mapping to sRGB, the sky gradient with the sun's disc and clouds,
//           shadows filtered by the hardware's 2×2 compare, the edge blend as a shader;
//   high    medium with 4× MSAA (resolved by glBlitFramebuffer), 3×3 filtered shadow taps (a
//           4×4-texel footprint) in a 2048² map, and a second cascade four times as wide;
//   ultra   high with a 16-tap Poisson shadow filter in 4096² maps over squares twice as wide.
// `auto` picks low on a software rasteriser (llvmpipe, softpipe, swrast) and high on a GPU.

#include <optional>
#include <string>
#include <string_view>

#include "render/render_settings.h"

namespace redline {

/// The low preset's render scale (render_scale.h): its scene drawn at this fraction of the
/// window's width and height and scaled up. Chosen by the pictures and the frame times of
/// docs/measurements/2026-12-21-low-render-scale.md. The other presets draw at 1.
inline constexpr float kLowRenderScale = 0.75f;

/// "auto", "low", "medium", "high", "ultra"; nullopt for anything else.
std::optional<QualityPreset> parseQualityPreset(std::string_view name);
const char* qualityPresetName(QualityPreset preset);

/// Whether GL_RENDERER names one of Mesa's CPU rasterisers: llvmpipe, softpipe, or the old
/// swrast ("Software Rasterizer").
bool softwareRasteriser(std::string_view gl_renderer);

/// `preset`, with Auto resolved by the rasteriser: low on a software one, high on a GPU.
QualityPreset resolveQuality(QualityPreset preset, std::string_view gl_renderer);
/// The same where the caller knows already whether the rasteriser is a software one
/// (Renderer::softwareRasteriser). Its own name: a string literal would convert to bool first.
QualityPreset resolveQualityFor(QualityPreset preset, bool software_rasteriser);

/// The settings a resolved preset (not Auto) stands for; the effect switches (shadows,
/// antialias, fog, mirror) at their defaults, on. Auto is the caller's bug: it throws
/// std::invalid_argument (resolve it first with resolveQuality).
RenderSettings renderSettingsFor(QualityPreset resolved);

}  // namespace redline
