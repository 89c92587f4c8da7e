#include "app/cli/laptime_trace.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/units.h"
#include "sim/laptime/wheel_drive.h"

namespace redline {

Result<bool> writeLaptimeTrace(const std::string& path, const LapPath& lap_path, const LapTimeCar& car,
                               const LapTimeResult& lap) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "distance_m,time_s,speed_kmh,gear,rpm,lat_g,long_g,curvature_1pm,limit\n";
    const std::size_t n = lap.speed_mps.size();
    double distance = 0;
    char line[256];
    for (std::size_t i = 0; i < n; ++i) {
      const double v = lap.speed_mps[i];
      const std::size_t j = (i + 1) % n;
      const bool last_open = !lap_path.closed && i + 1 == n;
      // v² = v₀² + 2·a·s over the step to the next point.
      const double a = last_open ? 0.0 : (lap.speed_mps[j] * lap.speed_mps[j] - v * v) / (2 * lap_path.step_m[i]);
      const WheelDrive drive = bestGearDrive(car, v);
      std::snprintf(line, sizeof line, "%.2f,%.4f,%.2f,%d,%.0f,%.3f,%.3f,%.6f,%s\n", distance, lap.elapsed_s[i],
                    units::mpsToKmh(v), drive.gear, drive.rpm, v * v * lap_path.curvature[i] / units::kGravity,
                    a / units::kGravity, lap_path.curvature[i], speedLimitName(lap.limit[i]));
      out << line;
      distance += lap_path.step_m[i];
    }
    if (!out) return Error{path, 0, "--trace", "a writable file", "a write error"};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{path, 0, "--trace", "a writable file", ec.message()};
  return true;
}

}  // namespace redline
