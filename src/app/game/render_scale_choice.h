#pragma once
// The render scale a game window draws at (render/render_scale.h): --render-scale (checked by the
// play command), else settings.toml's display.render_scale (0 there: none chosen), else the
// resolved quality preset's own.

#include <string>

#include "render/quality_preset.h"
#include "render/render_scale.h"

namespace redline {

inline float chosenRenderScale(const std::string& flag, double settings_scale, QualityPreset resolved) {
  if (!flag.empty()) return parseRenderScale(flag).value_or(1.0f);
  if (settings_scale > 0) return static_cast<float>(settings_scale);
  return renderSettingsFor(resolved).render_scale;
}

}  // namespace redline
