#pragma once
// The render scale: the 3-D scene drawn into an offscreen target this fraction of the window's
// width and of its height (per axis: 0.5 is a quarter of the pixels), then scaled up to the
// window with a sharpening filter (passes/upscale_pass.h); the HUD and the menus are drawn after,
// at the window's own pixels. What today's games call render scale or resolution scale on their
// low presets: on a software rasteriser most of a frame's cost is per pixel (about three quarters
// of the low preset's on llvmpipe, docs/measurements/2026-12-21-low-frame-llvmpipe.md set 4).
//
// Limits: from 0.25 (a 1280×720 window's scene at 320×180, the least that still shows a car and a
// road) to 1 (the window's own pixels, no upscale). Above 1 (supersampling) is not offered: the
// presets that want smoother edges have MSAA.

#include <optional>
#include <string_view>

namespace redline {

inline constexpr float kRenderScaleMin = 0.25f;
inline constexpr float kRenderScaleMax = 1.0f;

/// A number from kRenderScaleMin to kRenderScaleMax written as a plain decimal ("0.75", "1");
/// nullopt for anything else (text, spaces, a sign, an exponent, a unit, out of range).
std::optional<float> parseRenderScale(std::string_view text);

/// The scene target's side for a window side of `window_px` at `scale` (clamped to the limits):
/// round(window_px·scale), at least 1.
int scaledSidePx(int window_px, float scale);

}  // namespace redline
