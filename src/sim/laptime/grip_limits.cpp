#include "sim/laptime/grip_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/units.h"
#include "sim/laptime/wheel_drive.h"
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

// The largest x in [0, hi] where margin(x) ≥ 0, for a continuous margin that is ≥ 0 on [0, x*]
// and < 0 beyond: hi where it holds there, 0 where it fails at 0. Found by the Illinois
// method (regula falsi, the end that stays put twice having its margin halved): the margins
// here are smooth but for a kink where an inner wheel lifts, so it closes the bracket in about
// ten steps where halving it took 45; a step that lands outside the bracket's middle 98 %
// bisects instead, so it never does worse than halving. It returns the bracket's holding end.
template <typename Margin>
double largestHolding(const Margin& margin, double hi) {
  double f_hi = margin(hi);
  if (f_hi >= 0) return hi;
  double lo = 0, f_lo = margin(lo);
  if (!(f_lo >= 0)) return 0;
  const double tolerance = kRelativeTolerance * hi;
  int kept = 0;  // +: lo stayed put in a row, −: hi did.
  for (int i = 0; i < kMaxBisections && hi - lo > tolerance; ++i) {
    double x = lo + (hi - lo) * f_lo / (f_lo - f_hi);
    const double edge = 0.01 * (hi - lo);
    if (!(x > lo + edge && x < hi - edge)) x = 0.5 * (lo + hi);
    const double f = margin(x);
    if (f >= 0) {
      lo = x;
      f_lo = f;
      if (kept < 0) f_hi *= 0.5;  // hi stayed put twice: pull the secant towards it.
      kept = kept < 0 ? kept - 1 : -1;
    } else {
      hi = x;
      f_hi = f;
      if (kept > 0) f_lo *= 0.5;
      kept = kept > 0 ? kept + 1 : 1;
    }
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
    return axlePeakN(tire, std::max(0.0, axle_N + gains * force * transfer), 0) - share * force;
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

namespace {

// What one wheel at u of its peak drags by (N): its force times the sine of the slip angle that
// gives it.
double wheelSlipDragN(const TireSettings& tire, double fz_N, double u) {
  if (fz_N <= 0) return 0.0;
  const double r = 1 - std::cbrt(1 - u);
  const double tan_alpha = r * slidingOnset(tire, fz_N) / corneringStiffness(tire, fz_N);
  return u * tirePeakN(tire, fz_N) * tan_alpha / std::sqrt(1 + tan_alpha * tan_alpha);
}

// The slip drag at lateral acceleration `a` (N), each axle giving its yaw-balance share at the
// loads the cornering alone gives (the drive's own small shifts of load and share, below, are
// left out of it: they move the 1-2 kN of drag by about 1 % of itself).
double slipDragAtN(const LapTimeCar& car, const PathPoint& p, double v, double a) {
  if (!car.tires_slip || !(a > 0)) return 0;
  const WheelLoads w = wheelLoads(car, p, v, a);
  const auto axle = [&](const TireSettings& tire, double outer_N, double inner_N, double share) {
    const double peak = tirePeakN(tire, outer_N) + tirePeakN(tire, inner_N);
    if (!(peak > 0)) return 0.0;
    const double u = std::clamp(share * car.mass_kg * a / peak, 0.0, 1.0);
    return wheelSlipDragN(tire, outer_N, u) + wheelSlipDragN(tire, inner_N, u);
  };
  return axle(car.front_tire, w.front_outer_N, w.front_inner_N, car.front_weight_fraction) +
         axle(car.rear_tire, w.rear_outer_N, w.rear_inner_N, 1 - car.front_weight_fraction);
}

// How much harder a differential drives its inner wheel than its outer one in a steady corner
// (N at the road), the axle pushing `axle_N` in all at rolling radius r on a track t, the
// wheels' loads `inner_N` and `outer_N`, on a path of curvature κ = a/v².
//   The outer wheel runs a path t·κ longer per metre than the inner, so an open axle turns it
//   faster. A plate limited-slip unit moves torque from the faster side to the slower, up to
//   a difference of preload + lock·|T| between the wheels (T = axle_N·r its input, lock_drive
//   pushing, lock_coast on the overrun: sim/driveline/differential.h, which moves T_x of half
//   that each way). Short of that the two wheels turn together and the tires take up the
//   path's difference as slip ratio, +t·κ/2 on the inner and −t·κ/2 on the outer, which with
//   their longitudinal stiffnesses Cκ pushes them apart by (Cκ,in + Cκ,out)·t·κ/2. The unit
//   slips at whichever is less:
//     ΔF = min((preload + lock·|F·r|)/r, (Cκ,in + Cκ,out)·t·κ/2)
//   By hand, the R8's rear on the 45.72 m skidpad at its limit, pushing about 1.9 kN through
//   r = 0.322 m: (50 + 0.25 × 610)/0.322 ≈ 630 N against a locked pair's ~3 kN, so the plates
//   slip (a per-wheel probe of the sim's car read 770 N there, docs/design.md).
//   0 for an open differential (all three values 0) or one with no radius.
double diffPushN(const LimitedSlipSettings& lsd, double axle_N, double radius_m, double track_m,
                 const TireSettings& tire, double inner_N, double outer_N, double curvature) {
  if (!(radius_m > 0)) return 0;
  const double lock = axle_N >= 0 ? lsd.lock_drive : lsd.lock_coast;
  const double capacity = (lsd.preload_Nm + lock * std::fabs(axle_N) * radius_m) / radius_m;
  if (!(capacity > 0)) return 0;
  const double stiff = (inner_N > 0 ? longitudinalStiffness(tire, inner_N) : 0.0) +
                       (outer_N > 0 ? longitudinalStiffness(tire, outer_N) : 0.0);
  return std::min(capacity, stiff * track_m * std::fabs(curvature) / 2);
}

// What one wheel at load Fz gives towards the corner's centre with `fx_N` of its force along
// it (N): the friction circle leaves √(P² − Fx²) across the wheel, cos α* of which pulls the car
// round (cornerPeakN). The drive's own lean into the corner, Fx·sin α, is left out (a few tens
// of newtons on the front, the axle that runs out first here).
double cornerPeakWithDriveN(const LapTimeCar& car, const TireSettings& tire, double fz_N, double fx_N) {
  const double peak = tirePeakN(tire, fz_N);
  if (!(peak > std::fabs(fx_N))) return 0;
  const double across = std::sqrt(peak * peak - fx_N * fx_N);
  return peak > 0 ? cornerPeakN(car, tire, fz_N) * across / peak : 0.0;
}

}  // namespace

// In a steady corner the car holds its speed, so the driven wheels push the drag, the rolling
// resistance and the slip drag at `a`: F = D(v) + R(v) + F_slip(a), split front_drive_share :
// rest. That force (a) moves F·h/L of load off the front (wheelLoads), (b) takes each driven
// wheel's Fx out of its friction circle, and (c) through a limited-slip differential pushes
// the inner wheel ΔF harder than the outer one (diffPushN): a yaw moment
//   M = ΔF_f·t_f/2 + ΔF_r·t_r/2
// turning the car out of the corner, which the axles' side forces must answer. With the front
// axle a = (1 − w_f)·L ahead of the centre of mass and the rear b = w_f·L behind, the yaw
// balance F_y,f·a − F_y,r·b = M and F_y,f + F_y,r = m·a_y give
//   F_y,f = w_f·m·a_y + M/L,   F_y,r = (1 − w_f)·m·a_y − M/L:
// the front carries M/L more than its weight's share (the R8 on the skidpad, by hand: 630 N ×
// 1.593/2 / 2.65 ≈ 190 N, 2.8 % of its 6.8 kN), the rear as much less. Measured with the
// bound itself: 0.993 g on the skidpad with none of this, 0.965 g with the drive, 0.948 g with
// the differential too; the sim's car holds 0.941 g.
double lateralLimitMps2(const LapTimeCar& car, const PathPoint& p, double v) {
  const double wf = car.front_weight_fraction;
  const double L = car.wheelbase_m;
  const double resist = car.dragN(v) + rollingResistanceN(car, v);
  const auto holds = [&](double a) {
    const double drive = resist + slipDragAtN(car, p, v, a);
    const WheelLoads w = wheelLoads(car, p, v, a, drive);
    const double curvature = v > 0 ? a / (v * v) : 0.0;
    const double front_N = car.front_drive_share * drive, rear_N = drive - front_N;
    const double push_f = diffPushN(car.front_diff, front_N, car.front_wheel_radius_m, car.track_front_m,
                                    car.front_tire, w.front_inner_N, w.front_outer_N, curvature);
    const double push_r = diffPushN(car.rear_diff, rear_N, car.rear_wheel_radius_m, car.track_rear_m,
                                    car.rear_tire, w.rear_inner_N, w.rear_outer_N, curvature);
    const double moment = push_f * car.track_front_m / 2 + push_r * car.track_rear_m / 2;
    const double front =
        cornerPeakWithDriveN(car, car.front_tire, w.front_outer_N, 0.5 * (front_N - push_f)) +
        cornerPeakWithDriveN(car, car.front_tire, w.front_inner_N, 0.5 * (front_N + push_f));
    const double rear = cornerPeakWithDriveN(car, car.rear_tire, w.rear_outer_N, 0.5 * (rear_N - push_r)) +
                        cornerPeakWithDriveN(car, car.rear_tire, w.rear_inner_N, 0.5 * (rear_N + push_r));
    return std::min(front - (wf * car.mass_kg * a + moment / L), rear - ((1 - wf) * car.mass_kg * a - moment / L));
  };
  // Neither axle gives more than the ceiling μ times its load, and the front's need is never
  // less than its weight's share (M ≥ 0), so that share bounds a; a car with no front weight,
  // by its rear's.
  const AxleLoads axle = axleLoads(car, p, v);
  const double mu = ceilingMu(car);
  const double hi = wf > 0 ? mu * axle.front_N / (wf * car.mass_kg) : mu * axle.rear_N / car.mass_kg;
  return std::min(largestHolding(holds, hi), car.lateral_accel_cap_mps2);
}

double slipDragN(const LapTimeCar& car, const PathPoint& p, double v) {
  if (!car.tires_slip) return 0;
  return slipDragAtN(car, p, v, std::min(lateralDemandMps2(forces(p), v), lateralLimitMps2(car, p, v)));
}

double corneringSpeedMps(const LapTimeCar& car, const PathPoint& p) {
  const Linear f = forces(p);
  if (f.a1 == 0 && f.a0 == 0) return kInfinity;  // Nothing to hold: a level straight.
  const auto holds = [&](double v) { return lateralLimitMps2(car, p, v) - lateralDemandMps2(f, v); };
  if (!(holds(0) >= 0)) return 0;  // Banked so steeply that the car slides down it at rest.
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
