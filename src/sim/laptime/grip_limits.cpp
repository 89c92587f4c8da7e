#include "sim/laptime/grip_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/units.h"
#include "sim/tire/brush_tire.h"

namespace redline {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Bisections stop where the bracket is this small against its top: far below anything a lap
// time can show, and reached in about 45 halvings.
constexpr double kRelativeTolerance = 1e-13;
constexpr int kMaxBisections = 200;
// The cornering speed is looked for up to here (720 km/h): a point whose grip holds at this speed
// never limits any car, and is taken as unlimited.
constexpr double kSpeedCeilingMps = 200;

// The per-unit-mass forces as linear functions of u = v²: f_y = a1·u + a0, n_body = b1·u + b0
// (the road's normal force on the body, without the downforce).
struct Linear {
  double a1, a0, b1, b0;
};

Linear forces(const PathPoint& p) {
  const double c = std::cos(p.banking_rad), s = std::sin(p.banking_rad);
  return {p.curvature * c + p.vertical_curvature * s, units::kGravity * s,
          p.vertical_curvature * c - p.curvature * s, units::kGravity * c};
}

double lateralDemandMps2(const Linear& f, double v) { return std::fabs(f.a1 * v * v + f.a0); }

// Axle loads at speed v before any transfer (N): the road's normal force on the body shared as
// the weight is, the downforce as the car file splits it.
struct AxleLoads {
  double front_N, rear_N;
};

AxleLoads axleLoads(const LapTimeCar& car, const PathPoint& p, double v) {
  const Linear f = forces(p);
  const double body_N = std::max(0.0, f.b1 * v * v + f.b0) * car.mass_kg;
  const double down_N = car.downforceN(v);
  return {body_N * car.front_weight_fraction + down_N * car.downforce_front_share,
          body_N * (1 - car.front_weight_fraction) + down_N * (1 - car.downforce_front_share)};
}

// One tire's most at load Fz (N): the car's own tire law.
double tirePeakN(const TireSettings& tire, double fz_N) { return fz_N > 0 ? peakMu(tire, fz_N) * fz_N : 0.0; }

// What one tire at load Fz gives towards the corner's centre at its peak (N): a slipping tire's
// force is square to the wheel, which runs at its peak slip angle α* to its path (tan α* =
// 3μFz/Cα, where the whole patch slides), so cos α* of it pulls the car round and sin α* drags
// (slipDragN). The geometric rest, each axle's path turned a/R or b/R from the centre of mass's,
// cancels between the axles by the yaw balance.
double cornerPeakN(const LapTimeCar& car, const TireSettings& tire, double fz_N) {
  const double peak = tirePeakN(tire, fz_N);
  if (!car.tires_slip || !(peak > 0)) return peak;
  const double tan_alpha = slidingOnset(tire, fz_N) / corneringStiffness(tire, fz_N);
  return peak / std::sqrt(1 + tan_alpha * tan_alpha);
}

// An axle's two tires at `axle_N` with ΔF moved from the inner to the outer wheel (N).
double axlePeakN(const TireSettings& tire, double axle_N, double transfer_N) {
  if (axle_N <= 0) return 0;
  const double outer = std::min(axle_N, 0.5 * axle_N + transfer_N);  // The inner wheel lifts at
  return tirePeakN(tire, outer) + tirePeakN(tire, axle_N - outer);   // ΔF = half the axle's load.
}

// The largest x in [0, hi] where holds(x), for a predicate true on [0, x*] and false beyond:
// hi where it holds there, 0 where it fails at 0.
template <typename Holds>
double largestHolding(const Holds& holds, double hi) {
  if (holds(hi)) return hi;
  double lo = 0;
  if (!holds(lo)) return 0;
  for (int i = 0; i < kMaxBisections && hi - lo > kRelativeTolerance * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (holds(mid) ? lo : hi) = mid;
  }
  return lo;
}

// No tire law here gives more than peak_mu·(1 + load_sensitivity) (the μ of a wheel at no load):
// a ceiling for every bisection's bracket.
double ceilingMu(const LapTimeCar& car) {
  const auto most = [](const TireSettings& t) { return t.peak_mu * (1 + std::max(0.0, t.load_sensitivity)); };
  return std::max(most(car.front_tire), most(car.rear_tire));
}

// The most an axle pushes (or brakes) the long way, taking `share` of the force F, with F moving
// F·h/L of load onto it (`gains` +1) or off it (−1): the largest F with share·F ≤ P(A ± F·h/L),
// +∞ where it gains load faster than it needs grip.
double longitudinalBoundN(const LapTimeCar& car, const TireSettings& tire, double axle_N, double share,
                          double gains) {
  const double transfer = car.cg_height_m / car.wheelbase_m;
  const auto holds = [&](double force) {
    return share * force <= axlePeakN(tire, std::max(0.0, axle_N + gains * force * transfer), 0);
  };
  // An axle's load is never more than the whole car's weight and the force that moves load
  // onto it: a bound at a hundred times the weight that still holds is no bound at all.
  const double hi = 100 * ceilingMu(car) * car.mass_kg * units::kGravity + 100 * axle_N;
  const double bound = largestHolding(holds, hi);
  return bound >= hi ? kInfinity : bound;
}

}  // namespace

WheelLoads wheelLoads(const LapTimeCar& car, const PathPoint& p, double v, double lateral_mps2,
                      double longitudinal_N) {
  const AxleLoads axle = axleLoads(car, p, v);
  const double pitch = longitudinal_N * car.cg_height_m / car.wheelbase_m;
  const double front = std::max(0.0, axle.front_N - pitch), rear = std::max(0.0, axle.rear_N + pitch);
  const double roll_Nm = car.mass_kg * std::fabs(lateral_mps2) * car.cg_height_m;
  const double front_transfer = car.roll_stiffness_front_share * roll_Nm / car.track_front_m;
  const double rear_transfer = (1 - car.roll_stiffness_front_share) * roll_Nm / car.track_rear_m;
  WheelLoads w;
  w.front_outer_N = std::min(front, 0.5 * front + front_transfer);
  w.front_inner_N = front - w.front_outer_N;
  w.rear_outer_N = std::min(rear, 0.5 * rear + rear_transfer);
  w.rear_inner_N = rear - w.rear_outer_N;
  return w;
}

double lateralLimitMps2(const LapTimeCar& car, const PathPoint& p, double v) {
  const double wf = car.front_weight_fraction;
  const auto holds = [&](double a) {
    const WheelLoads w = wheelLoads(car, p, v, a);
    const double front = cornerPeakN(car, car.front_tire, w.front_outer_N) + cornerPeakN(car, car.front_tire, w.front_inner_N);
    const double rear = cornerPeakN(car, car.rear_tire, w.rear_outer_N) + cornerPeakN(car, car.rear_tire, w.rear_inner_N);
    return wf * car.mass_kg * a <= front && (1 - wf) * car.mass_kg * a <= rear;
  };
  // Neither axle gives more than the ceiling μ times its load, so the weaker one's share bounds a.
  const AxleLoads axle = axleLoads(car, p, v);
  const double mu = ceilingMu(car);
  double hi = kInfinity;
  if (wf > 0) hi = std::min(hi, mu * axle.front_N / (wf * car.mass_kg));
  if (wf < 1) hi = std::min(hi, mu * axle.rear_N / ((1 - wf) * car.mass_kg));
  return std::min(largestHolding(holds, hi), car.lateral_accel_cap_mps2);
}

double slipDragN(const LapTimeCar& car, const PathPoint& p, double v) {
  if (!car.tires_slip) return 0;
  const double a = std::min(lateralDemandMps2(forces(p), v), lateralLimitMps2(car, p, v));
  if (!(a > 0)) return 0;
  const WheelLoads w = wheelLoads(car, p, v, a);
  // One wheel at `u` of its peak: its force times the sine of the slip angle that gives it.
  const auto wheel = [](const TireSettings& tire, double fz_N, double u) {
    if (fz_N <= 0) return 0.0;
    const double r = 1 - std::cbrt(1 - u);
    const double tan_alpha = r * slidingOnset(tire, fz_N) / corneringStiffness(tire, fz_N);
    return u * tirePeakN(tire, fz_N) * tan_alpha / std::sqrt(1 + tan_alpha * tan_alpha);
  };
  const auto axle = [&](const TireSettings& tire, double outer_N, double inner_N, double share) {
    const double peak = tirePeakN(tire, outer_N) + tirePeakN(tire, inner_N);
    if (!(peak > 0)) return 0.0;
    const double u = std::clamp(share * car.mass_kg * a / peak, 0.0, 1.0);
    return wheel(tire, outer_N, u) + wheel(tire, inner_N, u);
  };
  return axle(car.front_tire, w.front_outer_N, w.front_inner_N, car.front_weight_fraction) +
         axle(car.rear_tire, w.rear_outer_N, w.rear_inner_N, 1 - car.front_weight_fraction);
}

double corneringSpeedMps(const LapTimeCar& car, const PathPoint& p) {
  const Linear f = forces(p);
  if (f.a1 == 0 && f.a0 == 0) return kInfinity;  // Nothing to hold: a level straight.
  const auto holds = [&](double v) { return lateralDemandMps2(f, v) <= lateralLimitMps2(car, p, v); };
  if (!holds(0)) return 0;  // Banked so steeply that the car slides down it at rest.
  // The speeds that hold are one interval from 0, so a bisection finds its end: an axle's peak
  // is a concave function of its wheels' loads (each μ(Fz)·Fz is, and an inner wheel lifting
  // takes a min of two), the loads are linear in a and in u = v², so the (a, u) an axle holds
  // form a convex set and a_y,max(u) is concave (cos α*, falling slowly with the load, keeps it
  // so); the demand |a₁·u + a₀| is convex, and a concave less a convex function of u is ≥ 0 on
  // one interval.
  const double v = largestHolding(holds, kSpeedCeilingMps);
  return v >= kSpeedCeilingMps ? kInfinity : v;
}

double ellipseShare(const LapTimeCar& car, const PathPoint& p, double v) {
  const double limit = lateralLimitMps2(car, p, v);
  if (limit <= 0) return 0;
  const double ratio = std::min(1.0, lateralDemandMps2(forces(p), v) / limit);
  return std::sqrt(1 - ratio * ratio);
}

double tractionLimitN(const LapTimeCar& car, const PathPoint& p, double v) {
  const AxleLoads load = axleLoads(car, p, v);
  const double d = car.front_drive_share;
  return std::min(longitudinalBoundN(car, car.front_tire, load.front_N, d, -1),
                  longitudinalBoundN(car, car.rear_tire, load.rear_N, 1 - d, +1));
}

double brakeGripLimitN(const LapTimeCar& car, const PathPoint& p, double v) {
  const AxleLoads load = axleLoads(car, p, v);
  const double b = car.brake_front_bias;
  return std::min(longitudinalBoundN(car, car.front_tire, load.front_N, b, +1),
                  longitudinalBoundN(car, car.rear_tire, load.rear_N, 1 - b, -1));
}

double brakeLimitN(const LapTimeCar& car, const PathPoint& p, double v) {
  return std::min(brakeGripLimitN(car, p, v), car.brake_torque_Nm / car.brake_radius_m);
}

}  // namespace redline
