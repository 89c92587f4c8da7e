#include "render/render_scale.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace redline {

std::optional<float> parseRenderScale(std::string_view text) {
  // A plain decimal: strtod alone would take leading spaces, exponents and hex too.
  if (text.empty() || text.size() > 32 || text.find_first_not_of("0123456789.") != std::string_view::npos) return std::nullopt;
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  if (v < kRenderScaleMin || v > kRenderScaleMax) return std::nullopt;
  return static_cast<float>(v);
}

int scaledSidePx(int window_px, float scale) {
  const float s = std::clamp(std::isfinite(scale) ? scale : kRenderScaleMax, kRenderScaleMin, kRenderScaleMax);
  return std::max(1, static_cast<int>(std::lround(static_cast<double>(window_px) * s)));
}

}  // namespace redline
