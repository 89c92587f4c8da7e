#include "sim/laptime/lap_path.h"

#include <cmath>
#include <numeric>
#include <string>

namespace redline {
namespace {

Error pathError(const std::string& key, const std::string& expected, const std::string& got) {
  Error e;
  e.key = key;
  e.expected = expected;
  e.got = got;
  return e;
}

// Grade and vertical curvature from the heights along a closed loop of steps:
//   grade_i = (z_{i+1} − z_i) / s_i,   κ_v,i = (grade_i − grade_{i−1}) / ((s_{i−1} + s_i) / 2).
void fillSlopes(LapPath& path, const std::vector<double>& z) {
  const std::size_t n = z.size();
  path.grade.assign(n, 0.0);
  path.vertical_curvature.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    path.grade[i] = (z[(i + 1) % n] - z[i]) / path.step_m[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    path.vertical_curvature[i] =
        (path.grade[i] - path.grade[prev]) / (0.5 * (path.step_m[prev] + path.step_m[i]));
  }
}

bool allFinite(const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

}  // namespace

double LapPath::length() const {
  const std::size_t used = closed ? step_m.size() : (step_m.empty() ? 0 : step_m.size() - 1);
  return std::accumulate(step_m.begin(), step_m.begin() + static_cast<std::ptrdiff_t>(used), 0.0);
}

Result<bool> checkLapPath(const LapPath& path) {
  const std::size_t n = path.curvature.size();
  if (n < 3) return pathError("path", "at least 3 points", std::to_string(n));
  if (path.step_m.size() != n) {
    return pathError("path.step_m", std::to_string(n) + " steps, one per point", std::to_string(path.step_m.size()));
  }
  const std::pair<const char*, const std::vector<double>*> optional[] = {
      {"path.banking_rad", &path.banking_rad},
      {"path.grade", &path.grade},
      {"path.vertical_curvature", &path.vertical_curvature}};
  for (const auto& [key, values] : optional) {
    if (!values->empty() && values->size() != n) {
      return pathError(key, "none or " + std::to_string(n) + " values", std::to_string(values->size()));
    }
    if (!allFinite(*values)) return pathError(key, "finite values", "a NaN or infinity");
  }
  if (!allFinite(path.curvature)) return pathError("path.curvature", "finite values (1/m)", "a NaN or infinity");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(path.step_m[i] > 0) || !std::isfinite(path.step_m[i])) {
      return pathError("path.step_m[" + std::to_string(i) + "]", "a finite distance > 0 (m)",
                       std::to_string(path.step_m[i]));
    }
  }
  if (!path.closed && !(path.start_speed_mps >= 0 && std::isfinite(path.start_speed_mps))) {
    return pathError("path.start_speed_mps", "a finite speed >= 0 (m/s)", std::to_string(path.start_speed_mps));
  }
  return true;
}

LapPath lapPathFromCenterline(const Centerline& line) {
  const int n = line.size();
  LapPath path;
  std::vector<double> z(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const CenterlinePoint& p = line[i];
    const CenterlinePoint& next = line[i + 1];
    path.curvature.push_back(p.curvature);
    path.step_m.push_back(std::hypot(next.position.x - p.position.x, next.position.y - p.position.y));
    path.banking_rad.push_back(p.banking_rad);
    z[static_cast<std::size_t>(i)] = p.position.z;
  }
  fillSlopes(path, z);
  return path;
}

LapPath lapPathFromRacingLine(const RacingLine& racing, const Centerline& line) {
  LapPath path;
  path.curvature = racing.curvature;
  path.step_m = racing.step_m;
  std::vector<double> z;
  for (std::size_t i = 0; i < racing.points.size(); ++i) {
    path.banking_rad.push_back(line[static_cast<int>(i)].banking_rad);
    z.push_back(racing.points[i].z);
  }
  fillSlopes(path, z);
  return path;
}

}  // namespace redline
