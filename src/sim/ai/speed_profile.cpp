#include "sim/ai/speed_profile.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "sim/aero/aero.h"
#include "sim/engine/torque_curve.h"

namespace redline {

void fillSpeedProfile(RacingLine& line, const CarLimits& limits) {
  const std::size_t n = line.curvature.size();
  line.limits = limits;
  std::vector<double>& v = line.speed_mps;
  // Hills: the grade takes g·sin θ from the brakes downhill and from the engine uphill, and the
  // road's vertical curvature κ_v = d²z/ds² unloads the tires over a crest and loads them in a
  // dip: the grip scales with the normal acceleration, (g + v²·κ_v) / g.
  std::vector<double> grade(n), vertical(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    const double back = std::max(1e-3, line.step_m[prev]), ahead = std::max(1e-3, line.step_m[i]);
    const double g_in = (line.points[i].z - line.points[prev].z) / back;
    const double g_out = (line.points[next].z - line.points[i].z) / ahead;
    grade[i] = g_out;
    vertical[i] = (g_out - g_in) / (0.5 * (back + ahead));
  }
  auto grip = [&](std::size_t i, double speed) {
    return std::clamp(1.0 + speed * speed * vertical[i] / units::kGravity, 0.2, 1.5);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double k = std::fabs(line.curvature[i]);
    // a_lat grows with downforce, itself ∝ v², and falls over a crest: iterate the fixed point.
    double speed = limits.top_speed_mps;
    if (k > 1e-6) {
      for (int it = 0; it < 6; ++it) {
        speed = std::min(limits.top_speed_mps, std::sqrt(limits.lateralAccel(speed) * grip(i, speed) / k));
      }
    }
    v[i] = speed;
  }
  auto circle = [&](std::size_t i, double speed) {
    const double ay = speed * speed * std::fabs(line.curvature[i]);
    const double ratio = std::min(1.0, ay / (limits.lateralAccel(speed) * grip(i, speed)));
    return std::sqrt(std::max(0.0, 1.0 - ratio * ratio)) * grip(i, speed);
  };
  for (int lap = 0; lap < 2; ++lap) {
    for (std::size_t i = 0; i < n; ++i) {  // Forwards: acceleration.
      const std::size_t j = (i + 1) % n;
      const double a = std::max(0.0, limits.driveAccel(v[i]) * circle(i, v[i]) - units::kGravity * grade[i]);
      v[j] = std::min(v[j], std::sqrt(v[i] * v[i] + 2 * a * line.step_m[i]));
    }
    for (std::size_t k = n; k-- > 0;) {  // Backwards: braking.
      const std::size_t j = (k + 1) % n;
      const double a = std::max(0.5, limits.brakeDecel(v[j]) * circle(j, v[j]) + units::kGravity * grade[k]);
      v[k] = std::min(v[k], std::sqrt(v[j] * v[j] + 2 * a * line.step_m[k]));
    }
  }
}

}  // namespace redline
