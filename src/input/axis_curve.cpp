#include "input/axis_curve.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {

// The travel past the deadzone as a fraction of the live range, then the gamma curve.
double shapeMagnitude(double magnitude, const AxisSettings& s) {
  const double dead = std::clamp(s.deadzone, 0.0, 0.9);
  const double full = std::clamp(s.saturation, dead + 1e-6, 1.0);
  const double t = std::clamp((magnitude - dead) / (full - dead), 0.0, 1.0);
  const double gamma = s.gamma > 0 ? s.gamma : 1.0;
  return std::pow(t, gamma);
}

}  // namespace

double shapeCentredAxis(double raw, const AxisSettings& settings) {
  if (!std::isfinite(raw)) return 0.0;
  double x = std::clamp(raw, -1.0, 1.0);
  if (settings.inverted) x = -x;
  const double out = shapeMagnitude(std::abs(x), settings);
  return x < 0 ? -out : out;
}

double shapePedal(double travel, const AxisSettings& settings) {
  if (!std::isfinite(travel)) return 0.0;
  double x = std::clamp(travel, 0.0, 1.0);
  if (settings.inverted) x = 1.0 - x;
  return shapeMagnitude(x, settings);
}

}  // namespace redline
