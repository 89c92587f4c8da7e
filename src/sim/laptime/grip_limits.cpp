#include "sim/laptime/grip_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/units.h"

namespace redline {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The per-unit-mass forces as linear functions of u = v²: f_y = a1·u + a0, n_total = b1·u + b0.
struct Linear {
  double a1, a0, b1, b0;
};

Linear forces(const LapTimeCar& car, const PathPoint& p) {
  const double c = std::cos(p.banking_rad), s = std::sin(p.banking_rad);
  const double aero = 0.5 * car.air_density_kg_m3 * car.lift_area_m2 / car.mass_kg;
  return {p.curvature * c + p.vertical_curvature * s, units::kGravity * s,
          p.vertical_curvature * c - p.curvature * s + aero, units::kGravity * c};
}

// Axle loads at constant speed (N): the road's normal force per unit mass shared as the weight
// is, the downforce as the car file splits it.
struct AxleLoads {
  double front_N, rear_N;
};

AxleLoads axleLoads(const LapTimeCar& car, const PathPoint& p, double v) {
  const Linear f = forces(car, p);
  const double u = v * v;
  const double aero_per_kg = 0.5 * car.air_density_kg_m3 * car.lift_area_m2 / car.mass_kg;
  const double body_N = std::max(0.0, (f.b1 - aero_per_kg) * u + f.b0) * car.mass_kg;
  const double down_N = car.downforceN(v);
  return {body_N * car.front_weight_fraction + down_N * car.downforce_front_share,
          body_N * (1 - car.front_weight_fraction) + down_N * (1 - car.downforce_front_share)};
}

// The bound F ≤ μ·A / (share ± μ·h/L) of one axle: +∞ where the load it gains outgrows its share.
double axleBound(double mu_load_N, double denominator) {
  return denominator > 0 ? mu_load_N / denominator : kInfinity;
}

}  // namespace

double corneringSpeedMps(const LapTimeCar& car, const PathPoint& p) {
  const Linear f = forces(car, p);
  const double mu = car.mu;
  double u = kInfinity;
  // f_y ≤ μ·n and −f_y ≤ μ·n, each (coefficient)·u ≤ (bound).
  const double coefficient[2] = {f.a1 - mu * f.b1, -f.a1 - mu * f.b1};
  const double bound[2] = {mu * f.b0 - f.a0, mu * f.b0 + f.a0};
  for (int k = 0; k < 2; ++k) {
    if (coefficient[k] > 0) u = std::min(u, std::max(0.0, bound[k]) / coefficient[k]);
  }
  return std::sqrt(u);
}

double ellipseShare(const LapTimeCar& car, const PathPoint& p, double v) {
  const Linear f = forces(car, p);
  const double u = v * v;
  const double capacity = car.mu * std::max(0.0, f.b1 * u + f.b0);
  if (capacity <= 0) return 0;
  const double ratio = std::min(1.0, std::fabs(f.a1 * u + f.a0) / capacity);
  return std::sqrt(1 - ratio * ratio);
}

double tractionLimitN(const LapTimeCar& car, const PathPoint& p, double v) {
  const AxleLoads load = axleLoads(car, p, v);
  const double transfer = car.mu * car.cg_height_m / car.wheelbase_m;
  const double d = car.front_drive_share;
  return std::min(axleBound(car.mu * load.front_N, d + transfer),
                  axleBound(car.mu * load.rear_N, (1 - d) - transfer));
}

double brakeGripLimitN(const LapTimeCar& car, const PathPoint& p, double v) {
  const AxleLoads load = axleLoads(car, p, v);
  const double transfer = car.mu * car.cg_height_m / car.wheelbase_m;
  const double b = car.brake_front_bias;
  return std::min(axleBound(car.mu * load.front_N, b - transfer),
                  axleBound(car.mu * load.rear_N, (1 - b) + transfer));
}

double brakeLimitN(const LapTimeCar& car, const PathPoint& p, double v) {
  return std::min(brakeGripLimitN(car, p, v), car.brake_torque_Nm / car.brake_radius_m);
}

}  // namespace redline
