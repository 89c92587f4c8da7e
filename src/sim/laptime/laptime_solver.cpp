#include "sim/laptime/laptime_solver.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/units.h"
#include "sim/laptime/grip_limits.h"
#include "sim/laptime/wheel_drive.h"

namespace redline {
namespace {

// Each pass goes round a lap twice: the first lap's end meets the second's start at a speed the
// passes have already settled, so the loop closes (as with the AI's speed profile).
constexpr int kLapsPerPass = 2;

struct Profile {
  std::vector<double> speed_mps;
  std::vector<SpeedLimit> limit;
};

PathPoint pointAt(const LapPath& path, std::size_t i) {
  PathPoint p;
  p.curvature = path.curvature[i];
  if (!path.banking_rad.empty()) p.banking_rad = path.banking_rad[i];
  if (!path.vertical_curvature.empty()) p.vertical_curvature = path.vertical_curvature[i];
  return p;
}

// Gravity along the path (m/s², positive helping the car on): −g·sin(atan(grade)).
double slopeAccel(const LapPath& path, std::size_t i) {
  if (path.grade.empty()) return 0;
  const double g = path.grade[i];
  return -units::kGravity * g / std::sqrt(1 + g * g);
}

// One forward step from point i at speed v over step i: the speed reached at i + 1 and what
// held the car back. The engine's pull also spins up the wheels and itself (rotatingMassKg);
// the tires' grip pushes the body alone, the engine supplying the spin on top:
//   a = min((F_engine − R + m·g_s) / (m + m_rot),  (F_traction − R)·e / m + g_s)
// with R drag, rolling and the tires' slip-angle drag in a corner, g_s gravity along the road.
std::pair<double, SpeedLimit> accelerate(const LapTimeCar& car, const LapPath& path, std::size_t i, double v) {
  const PathPoint p = pointAt(path, i);
  const WheelDrive drive = bestGearDrive(car, v);
  const double resist = car.dragN(v) + rollingResistanceN(car, v) + slipDragN(car, p, v);
  const double slope = slopeAccel(path, i);
  const double engine = (drive.force_N - resist + car.mass_kg * slope) / (car.mass_kg + rotatingMassKg(car, drive));
  // The lateral limit already keeps back the drive that holds the speed in the bend (grip_limits.h),
  // so the ellipse shares out what is left beyond it: at the limit the car holds its speed, on a
  // straight it has the whole traction less the resistance.
  const double tires = (tractionLimitN(car, p, v) - resist) * ellipseShare(car, p, v) / car.mass_kg + slope;
  const SpeedLimit limit =
      drive.gear == 0 ? SpeedLimit::RevLimit : (engine <= tires ? SpeedLimit::Power : SpeedLimit::Traction);
  const double a = std::min(engine, tires);
  return {std::sqrt(std::max(0.0, v * v + 2 * a * path.step_m[i])), limit};
}

// One backward step: the fastest speed at point i from which the car brakes to v at i + 1. The
// tires' grip slows the body (the brakes' torque stops the wheels' spin besides); the brakes'
// torque, where it is what limits, slows the body and the wheels' spin together. The engine is
// taken as declutched: its friction and its inertia, both small beside the brakes, are left out.
//   d = min((F_brake,tires·e + R) / m − g_s,  (T/r + R − m·g_s) / (m + m_wheels))
double brakeBack(const LapTimeCar& car, const LapPath& path, std::size_t i, double v_next) {
  const PathPoint p = pointAt(path, i + 1 < path.curvature.size() ? i + 1 : 0);
  const double resist = car.dragN(v_next) + rollingResistanceN(car, v_next) + slipDragN(car, p, v_next);
  const double slope = slopeAccel(path, i);
  const double tires = (brakeGripLimitN(car, p, v_next) * ellipseShare(car, p, v_next) + resist) / car.mass_kg - slope;
  const double torque = (car.brake_torque_Nm / car.brake_radius_m + resist - car.mass_kg * slope) /
                        (car.mass_kg + car.wheels_equivalent_mass_kg);
  const double d = std::min(tires, torque);
  return std::sqrt(std::max(0.0, v_next * v_next + 2 * d * path.step_m[i]));
}

// One step from point i at speed v while the box changes gear: no drive, so the car coasts,
// slowed by what resists it, the wheels' spin slowing with it (the engine is declutched):
//   a = (−R + m·g_s) / (m + m_wheels)
double coast(const LapTimeCar& car, const LapPath& path, std::size_t i, double v) {
  const PathPoint p = pointAt(path, i);
  const double resist = car.dragN(v) + rollingResistanceN(car, v) + slipDragN(car, p, v);
  const double a = (-resist + car.mass_kg * slopeAccel(path, i)) / (car.mass_kg + car.wheels_equivalent_mass_kg);
  return std::sqrt(std::max(0.0, v * v + 2 * a * path.step_m[i]));
}

// The forward pass drives the gear that pulls hardest (wheel_drive.h), and each change up to it
// costs shift_time_s with no drive: the pass coasts for that long, then pulls in the new gear.
// Only where the engine or the tires limit: a car held to a bend's speed is not at full
// throttle, and its change costs nothing the bend does not already take; there the pass takes
// whichever gear pulls hardest, for free, down as well as up (the speed fell: the brakes or the
// bend set the pace, not the engine). Pulling, it never changes down: the speed the shift's
// coast takes off puts the car back under the change's speed, and it does not change back.
Profile forwardPass(const LapTimeCar& car, const LapPath& path, const std::vector<double>& corner,
                    std::size_t start, double start_speed) {
  const std::size_t n = corner.size();
  Profile f{corner, std::vector<SpeedLimit>(n, SpeedLimit::Corner)};
  f.speed_mps[start] = start_speed;
  const std::size_t steps = path.closed ? kLapsPerPass * n : n - 1;
  int engaged = bestGearDrive(car, start_speed).gear;
  double shift_left_s = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const std::size_t i = (start + k) % n, j = (i + 1) % n;
    const double v = f.speed_mps[i];
    auto [reached, limit] = accelerate(car, path, i, v);
    const int best = bestGearDrive(car, v).gear;
    if (reached >= corner[j] || best == 0 || engaged == 0) {
      engaged = best;
      shift_left_s = 0;
    } else if (best > engaged && car.shift_time_s > 0 && shift_left_s <= 0) {
      shift_left_s = car.shift_time_s;
      engaged = best;
    }
    if (shift_left_s > 0) {
      reached = coast(car, path, i, v);
      limit = SpeedLimit::Power;
      shift_left_s -= path.step_m[i] / std::max(1e-3, 0.5 * (v + reached));
    }
    if (reached < corner[j]) {
      f.speed_mps[j] = reached;
      f.limit[j] = limit;
    } else {
      f.speed_mps[j] = corner[j];
      f.limit[j] = SpeedLimit::Corner;
    }
  }
  return f;
}

std::vector<double> backwardPass(const LapTimeCar& car, const LapPath& path, const std::vector<double>& corner,
                                 std::size_t start, double start_speed) {
  const std::size_t n = corner.size();
  std::vector<double> b = corner;
  b[start] = start_speed;
  const std::size_t steps = path.closed ? kLapsPerPass * n : n - 1;
  for (std::size_t k = 0; k < steps; ++k) {
    const std::size_t j = (start + n - k % n) % n, i = (j + n - 1) % n;
    b[i] = std::min(corner[i], brakeBack(car, path, i, b[j]));
  }
  return b;
}

Error stopsError(std::size_t i) {
  Error e;
  e.key = "path.step_m[" + std::to_string(i) + "]";
  e.expected = "a climb the car can make from the speed it arrives at";
  e.got = "the car stops there";
  return e;
}

}  // namespace

const char* speedLimitName(SpeedLimit limit) {
  switch (limit) {
    case SpeedLimit::Corner: return "corner";
    case SpeedLimit::Power: return "power";
    case SpeedLimit::Traction: return "traction";
    case SpeedLimit::Brake: return "brake";
    case SpeedLimit::RevLimit: return "rev_limit";
  }
  return "corner";
}

Result<LapTimeResult> simulateLap(const LapPath& path, const LapTimeCar& car) {
  if (const Result<bool> ok = checkLapPath(path); !ok) return ok.error();
  if (const Result<bool> ok = checkLapTimeCar(car); !ok) return ok.error();
  const std::size_t n = path.curvature.size();

  std::vector<double> corner(n);
  for (std::size_t i = 0; i < n; ++i) corner[i] = corneringSpeedMps(car, pointAt(path, i));

  // A lap starts at its slowest corner, whose speed nothing else lowers; with no corner at all,
  // at the flat top speed. An open road starts at its start and ends free.
  std::size_t start = 0;
  double forward_start = 0, backward_start = 0;
  std::size_t backward_from = n - 1;
  if (path.closed) {
    start = static_cast<std::size_t>(std::min_element(corner.begin(), corner.end()) - corner.begin());
    forward_start = backward_start = std::min(corner[start], flatTopSpeed(car).speed_mps);
    backward_from = start;
  } else {
    forward_start = std::min(path.start_speed_mps, corner[0]);
    backward_start = corner[n - 1];
  }
  const Profile forward = forwardPass(car, path, corner, start, forward_start);
  const std::vector<double> backward = backwardPass(car, path, corner, backward_from, backward_start);

  LapTimeResult r;
  r.speed_mps.resize(n);
  r.limit.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool braking = backward[i] < forward.speed_mps[i];
    r.speed_mps[i] = braking ? backward[i] : forward.speed_mps[i];
    r.limit[i] = braking ? SpeedLimit::Brake : forward.limit[i];
  }

  const std::size_t steps = path.closed ? n : n - 1;
  r.elapsed_s.assign(n, 0.0);
  double shares[5] = {0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < steps; ++i) {
    const std::size_t j = (i + 1) % n;
    const double mean = 0.5 * (r.speed_mps[i] + r.speed_mps[j]);
    if (!(mean > 1e-9)) return stopsError(i);
    r.lap_time_s += path.step_m[i] / mean;
    if (j != 0) r.elapsed_s[j] = r.lap_time_s;
    shares[static_cast<int>(r.limit[i])] += path.step_m[i];
  }
  r.length_m = path.length();
  const auto [lo, hi] = std::minmax_element(r.speed_mps.begin(), r.speed_mps.end());
  r.min_speed_mps = *lo;
  r.max_speed_mps = *hi;
  r.corner_share = shares[static_cast<int>(SpeedLimit::Corner)] / r.length_m;
  r.power_share = shares[static_cast<int>(SpeedLimit::Power)] / r.length_m;
  r.traction_share = shares[static_cast<int>(SpeedLimit::Traction)] / r.length_m;
  r.brake_share = shares[static_cast<int>(SpeedLimit::Brake)] / r.length_m;
  r.rev_limit_share = shares[static_cast<int>(SpeedLimit::RevLimit)] / r.length_m;
  return r;
}

}  // namespace redline
