#include "sim/laptime/wheel_drive.h"

#include <algorithm>

#include "core/units.h"
#include "sim/engine/torque_curve.h"

namespace redline {
namespace {
constexpr double kScanStepMps = 0.25;    // Coarse scan; the crossing is then bisected.
constexpr double kScanLimitMps = 300;    // No road car's pull outlasts drag this far.
constexpr int kBisections = 50;          // 0.25 m/s / 2^50: exact to double precision.

double excessN(const LapTimeCar& car, double v) {
  return bestGearDrive(car, v).force_N - car.dragN(v) - rollingResistanceN(car, v);
}
}  // namespace

WheelDrive bestGearDrive(const LapTimeCar& car, double speed_mps) {
  WheelDrive best;
  const int gears = static_cast<int>(car.gear_ratios.size());
  const double wheel_rpm = std::max(0.0, speed_mps) / car.wheel_radius_m / units::kRpmToRadPerS;
  for (int g = 1; g <= gears; ++g) {
    const double ratio = car.gear_ratios[static_cast<std::size_t>(g - 1)] * car.final_drive;
    const double rpm = wheel_rpm * ratio;
    const double limit = g == gears ? std::min(car.limiter_rpm, car.top_gear_rpm_cap) : car.limiter_rpm;
    if (rpm > limit) continue;
    if (g > 1 && rpm < car.idle_rpm) continue;
    const double engine_rpm = g == 1 ? std::max(rpm, car.launch_rpm) : rpm;
    const double force = tableTorqueNm(car.torque_curve, engine_rpm) * ratio * car.driveline_efficiency /
                         car.wheel_radius_m;
    if (force > best.force_N) best = {force, g, engine_rpm, engine_rpm > rpm};
  }
  return best;
}

double rotatingMassKg(const LapTimeCar& car, const WheelDrive& drive) {
  double mass = car.wheels_equivalent_mass_kg;
  if (drive.gear > 0 && !drive.clutch_slipping) {
    const double ratio = car.gear_ratios[static_cast<std::size_t>(drive.gear - 1)] * car.final_drive;
    mass += car.driveline_efficiency * car.engine_inertia_kg_m2 * ratio * ratio /
            (car.wheel_radius_m * car.wheel_radius_m);
  }
  return mass;
}

double rollingResistanceN(const LapTimeCar& car, double speed_mps) {
  return car.rolling_resistance * (car.mass_kg * units::kGravity + car.downforceN(speed_mps));
}

TopSpeed flatTopSpeed(const LapTimeCar& car) {
  double low = 0;
  for (double v = kScanStepMps; v <= kScanLimitMps; v += kScanStepMps) {
    if (excessN(car, v) > 0) {
      low = v;
      continue;
    }
    double high = v;
    for (int i = 0; i < kBisections; ++i) {
      const double mid = 0.5 * (low + high);
      (excessN(car, mid) > 0 ? low : high) = mid;
    }
    const WheelDrive below = bestGearDrive(car, low);
    const WheelDrive above = bestGearDrive(car, high);
    // Drag-limited: the pull is continuous across the crossing; rev-limited: it vanishes.
    const bool rev_limited = above.gear == 0 || below.force_N - above.force_N > 0.5 * below.force_N;
    return {low, rev_limited};
  }
  return {kScanLimitMps, false};
}

}  // namespace redline
