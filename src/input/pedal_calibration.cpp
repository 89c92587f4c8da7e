#include "input/pedal_calibration.h"

#include <algorithm>
#include <cmath>

namespace redline {

double PedalCalibration::update(double raw) {
  if (!std::isfinite(raw)) return travel(raw);
  if (!seen_) {
    min_ = max_ = raw;
    seen_ = true;
  }
  min_ = std::min(min_, raw);
  max_ = std::max(max_, raw);
  return travel(raw);
}

double PedalCalibration::travel(double raw) const {
  if (!calibrated() || !std::isfinite(raw)) return 0.0;
  const double t = std::clamp((raw - min_) / (max_ - min_), 0.0, 1.0);
  return released_is_high_ ? 1.0 - t : t;
}

void PedalCalibration::setRange(double min_raw, double max_raw) {
  if (!std::isfinite(min_raw) || !std::isfinite(max_raw)) return;
  min_ = std::min(min_raw, max_raw);
  max_ = std::max(min_raw, max_raw);
  seen_ = true;
}

}  // namespace redline
