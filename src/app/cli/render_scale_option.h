#pragma once
// --render-scale's value (render and play): a number from 0.25 to 1 (render/render_scale.h),
// else the one-line bad-input message (exit 2, shared/CLI.md) printed here for both commands.

#include <iostream>
#include <optional>
#include <string>

#include "render/render_scale.h"

namespace redline {

/// The scale `value` gives; nullopt, with the error on stderr, for anything else.
inline std::optional<float> parseRenderScaleOption(const std::string& value) {
  const std::optional<float> scale = parseRenderScale(value);
  if (!scale) {
    std::cerr << "redline: key '--render-scale': expected a number from 0.25 to 1 (the fraction of the window's "
                 "width and height the scene is drawn at), got '"
              << value << "'\n";
  }
  return scale;
}

}  // namespace redline
