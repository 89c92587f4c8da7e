#include "sim/ai/ai_driver.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {
constexpr double kCarWidthM = 2.0;
constexpr double kSideRoomM = 0.8;      // Clearance kept to a car alongside (m).
constexpr double kInLineRoomM = 0.3;    // Side to side closer than a body width plus this is touching (m).
constexpr double kYieldMps = 2.0;       // Kept off its line by a car alongside, the AI drops back this much (m/s)...
constexpr double kYieldAheadM = 2.5;    // Closer than this along the road, two cars are level (m).
constexpr double kHeldUpMps = 1.5;      // Passes only a car this much slower than the line's speed where it is (m/s).
constexpr double kHeldUpForS = 1.0;     // ...for this long: a car braking for a corner is not holding me up (s)...
constexpr double kPassUnderWayM = 0.5;  // Pulled out this far, a pass is under way (m).
constexpr double kPassFromM = 15;       // ...and only from within this much of its following gap (m).
constexpr double kPassRoomS = 4;        // A pass needs this long at my speed past the car without...
constexpr double kPassNoBrakeShare = 0.85;  // ...the line's speed falling below this share of mine (-).
constexpr double kAlongsideM = 5.0;     // Closer than this along the road counts as alongside (m).
constexpr double kLookForTrafficM = 60;
constexpr double kMinGapM = 7;          // Following: nose-to-nose gap at rest (m)...
constexpr double kTimeGapS = 0.6;       // ...plus this much time at speed (s).
constexpr double kGapGain = 0.5;        // Closing speed allowed per metre of spare gap (1/s).
constexpr double kPassOffsetM = 3.2;
constexpr double kPassEdgeRoomM = 2.0;  // Off its line, the car's centre stays this far inside the road (m).
constexpr double kJoinRateMps = 4.0;    // How fast a car off the grid moves onto its line (m/s).
constexpr double kOffLineSlowdown = 0.03;  // Off its line the profile's speed is too much: −3%/m.
constexpr double kIntegralLimitMS = 10;    // Anti-windup bound on ∫e dt (m·s).
constexpr double kCrossTrackSoftMps = 5;   // v₀: keeps the cross-track term gentle when slow.
}  // namespace

AiDriver::AiDriver(const Centerline& centerline, const RacingLine& line, const CarSettings& car,
                   const AiSettings& settings)
    : centerline_(&centerline), line_(&line), car_(car), settings_(settings) {}

DriverInput AiDriver::drive(const VehicleState& s, int index, double lap_distance_m,
                            const std::vector<TrafficCar>& traffic, double dt_s) {
  const Centerline& c = *centerline_;
  const RacingLine& r = *line_;
  const double speed = std::max(0.0, s.forward_speed_mps);
  const double spacing = c.length() / c.size();

  // Traffic: the rules of ai_driver.h.
  double speed_cap = 1e9;
  double wanted_shift = 0;
  const double my_lateral = c.lateralOffset(index, s.position);
  const std::size_t here = static_cast<std::size_t>(c.wrap(index));
  if (!joined_) {
    // Off the grid: start from where the car is and ease onto the line at kJoinRateMps,
    // rather than swerve across the road at once (the classic model's rigid tires would take
    // that swerve straight into the wall).
    join_m_ = my_lateral - r.offset_m[here];
    joined_ = true;
  }
  const double line_now = r.offset_m[here] + join_m_;  // Where the line alone puts me (m).
  const double half = c[index].half_width_m - kPassEdgeRoomM;
  bool beside = false;           // Whether a car is alongside.
  bool held_up_now = false;      // Whether a car ahead holds me up this tick.
  double lo = -half, hi = half;  // Where my line may go across the road, for the cars beside me (m).
  // Distance along the road from me to `t`, the short way round (m; negative: behind).
  auto gapTo = [&](const TrafficCar& t) {
    double gap = t.lap_distance_m - lap_distance_m;
    if (gap < -c.length() / 2) gap += c.length();
    if (gap > c.length() / 2) gap -= c.length();
    return gap;
  };
  // Whether a car other than `skip` holds the road at `lateral`, beside me or a little ahead.
  auto taken = [&](double lateral, const TrafficCar& skip) {
    for (const TrafficCar& o : traffic) {
      if (&o == &skip) continue;
      const double gap = gapTo(o);
      if (gap > -2 * kAlongsideM && gap < kLookForTrafficM &&
          std::fabs(o.lateral_m - lateral) < kCarWidthM + kSideRoomM) {
        return true;
      }
    }
    return false;
  };
  for (const TrafficCar& t : traffic) {
    const double gap = gapTo(t);
    const double across = t.lateral_m - my_lateral;  // Positive: it is to my left.
    if (std::fabs(gap) < kAlongsideM) {
      if (std::fabs(across) >= car_.chassis.body_width_m) {
        // Beside me: my line may come no nearer to it than a body width and kSideRoomM, but
        // that never pushes me away from where I am (two cars pushing each other off wander
        // across the road together, into the wall) unless it is nearly touching.
        beside = true;
        const double touch = car_.chassis.body_width_m + kInLineRoomM;
        if (across > 0) {
          hi = std::min(hi, std::min(std::max(t.lateral_m - kCarWidthM - kSideRoomM, my_lateral),
                                     t.lateral_m - touch));
        } else {
          lo = std::max(lo, std::max(std::min(t.lateral_m + kCarWidthM + kSideRoomM, my_lateral),
                                     t.lateral_m + touch));
        }
        // Kept off my line by it, and not ahead of it: drop back and tuck in behind, as a driver
        // yields into a corner they cannot take side by side.
        const bool kept_off = across > 0 ? line_now > t.lateral_m - kCarWidthM - kSideRoomM
                                         : line_now < t.lateral_m + kCarWidthM + kSideRoomM;
        // Level with it, the one of the two farther from the line yields (on a tie, the one on
        // the right), so that two cars never both wait for the other.
        const bool level = std::fabs(gap) < kYieldAheadM;
        const double mine = std::fabs(my_lateral - line_now), its = std::fabs(t.lateral_m - line_now);
        const bool yield = kept_off && (level ? (mine > its || (mine == its && across > 0)) : gap > 0);
        if (yield) speed_cap = std::min(speed_cap, t.speed_mps - kYieldMps);
        continue;
      }
      if (gap <= 0) continue;  // Nose to tail, behind me: its job to keep off.
    }
    // Ahead in my lane: follow it. Ahead in my line's lane, once I have pulled out to pass it:
    // keep passing (dropping the pass as soon as it is out of my lane would weave).
    const bool in_my_lane = std::fabs(across) <= kCarWidthM + kSideRoomM;
    const bool in_lines_lane = std::fabs(t.lateral_m - (my_lateral - shift_m_)) <= kCarWidthM + kSideRoomM;
    if (gap < 0 || gap > kLookForTrafficM || !(in_my_lane || in_lines_lane)) continue;
    const double wanted_gap = kMinGapM + kTimeGapS * speed;
    if (in_my_lane) speed_cap = std::min(speed_cap, t.speed_mps + kGapGain * (gap - wanted_gap));
    const double pass = t.lateral_m > 0 ? std::max(-half - t.lateral_m, -kPassOffsetM)
                                        : std::min(half - t.lateral_m, kPassOffsetM);
    // Pull out only into road no other car holds; otherwise follow. (Off a grid of two columns,
    // each car behind would otherwise pull out into the other column.)
    // And only past a car that holds me up, slower than the line's speed where it is: behind
    // a car as fast as mine, pulling out gains nothing and puts two cars side by side.
    const double line_there = r.speed_mps[static_cast<std::size_t>(c.wrap(index + static_cast<int>(gap / spacing)))];
    // Nor into a braking zone or a bend: off its line in a corner the car is on a tighter path
    // than the profile's speed allows, and runs wide. (Looked at only when the rest would pass:
    // the scan of the next 4 s of line is most of the AI's time, and nearly always unneeded.)
    auto clearRoad = [&] {
      double slowest_ahead = 1e9, tightest_ahead = 0;
      for (int i = 0, n = static_cast<int>((gap + kPassRoomS * speed) / spacing); i <= n; ++i) {
        const std::size_t j = static_cast<std::size_t>(c.wrap(index + i));
        slowest_ahead = std::min(slowest_ahead, r.speed_mps[j]);
        tightest_ahead = std::max(tightest_ahead, std::fabs(r.curvature[j]));
      }
      return slowest_ahead > kPassNoBrakeShare * speed && tightest_ahead < settings_.pass_max_curvature_per_m;
    };
    const bool held_up = t.speed_mps < line_there - kHeldUpMps && gap < wanted_gap + kPassFromM;
    // A pass under way (pulled out towards its side) goes on into the braking zone rather than
    // swerve back onto the line there; the bounds and the yield rule see it through.
    const bool under_way = pass * shift_m_ > 0 && std::fabs(shift_m_) > kPassUnderWayM;
    held_up_now = held_up_now || held_up;
    if (held_up && (under_way || (held_up_s_ >= kHeldUpForS && clearRoad())) && !taken(my_lateral + pass, t)) {
      wanted_shift += pass;
    }
  }
  held_up_s_ = held_up_now ? held_up_s_ + dt_s : 0;
  // Beside a car, hold my place across the road (the bounds above keep me off it) rather than
  // drift back onto the line under it.
  if (beside && wanted_shift == 0) wanted_shift = shift_m_;
  wanted_shift = std::clamp(wanted_shift, -kPassOffsetM, kPassOffsetM);
  const double step = settings_.shift_rate_mps * dt_s;
  shift_m_ += std::clamp(wanted_shift - shift_m_, -step, step);
  const double join_step = kJoinRateMps * dt_s;
  join_m_ -= std::clamp(join_m_, -join_step, join_step);
  {
    // Keep the line I follow out of the road beside the cars alongside: the shift takes up
    // what the line, the pass or the join would move into it. Squeezed, hold where I am.
    const double line_here = r.offset_m[here] + join_m_;  // After this tick's join.
    const double wanted = line_here + shift_m_;
    const double allowed = lo > hi ? my_lateral : std::clamp(wanted, lo, hi);
    if (allowed != wanted) shift_m_ = allowed - line_here;
  }

  // Steering (positive right; curvature and offsets positive left), on the shifted line a short
  // preview ahead of the car.
  const int ahead = index + static_cast<int>(std::lround(settings_.preview_s * speed / spacing));
  const CenterlinePoint& at = c[ahead];
  const std::size_t k = static_cast<std::size_t>(c.wrap(ahead));
  const std::size_t k_next = static_cast<std::size_t>(c.wrap(ahead + 1));
  const double limit = at.half_width_m - kPassEdgeRoomM;
  const double off = std::clamp(r.offset_m[k] + shift_m_ + join_m_, -limit, limit);
  const double kappa = r.curvature[k];
  const double line_heading =
      std::atan2(r.points[k_next].x - r.points[k].x, r.points[k_next].y - r.points[k].y);
  double heading_error = line_heading - headingRad(s);
  heading_error = std::atan2(std::sin(heading_error), std::cos(heading_error));
  const double error_left = c.lateralOffset(ahead, s.position) - off;  // Car left of its line.
  integral_ = std::clamp(integral_ + error_left * dt_s, -kIntegralLimitMS, kIntegralLimitMS);
  const double feed_forward = car_.chassis.wheelbase_m * kappa +
                              settings_.understeer_rad_per_g * speed * speed * kappa / 9.80665;
  const double line_yaw_rate = -speed * kappa;  // Right-positive, as the state's yaw rate.
  const double delta = -feed_forward + heading_error +
                       std::atan(settings_.cross_track_gain * error_left / (speed + kCrossTrackSoftMps)) +
                       settings_.yaw_damping_s * (line_yaw_rate - s.yaw_rate_radps) +
                       settings_.integral_gain * integral_;

  // Pedals: the slowest speed of the profile over the next moments, and any traffic cap.
  const int anticipate = static_cast<int>(std::lround(settings_.anticipation_s * speed / spacing)) + 1;
  double target = 1e9;
  for (int i = 0; i <= anticipate; ++i) target = std::min(target, r.speed_mps[static_cast<std::size_t>(c.wrap(index + i))]);
  target = std::min(target * (1.0 - kOffLineSlowdown * std::fabs(shift_m_)), speed_cap);
  const double error = target - speed;

  // No more lock than the tires can use at this speed, δ ≤ L·μg/v² plus the understeer allowance:
  // a car far off its line (a rolling start from the wrong side) turns back gently.
  const double usable = car_.chassis.wheelbase_m * settings_.steer_grip_g * 9.80665 /
                            std::max(1.0, speed * speed) +
                        settings_.understeer_rad_per_g + settings_.steer_allowance_rad;
  DriverInput in;
  in.steer = static_cast<float>(std::clamp(std::clamp(delta, -usable, usable) / car_.steering.max_angle_rad,
                                           -1.0, 1.0));
  if (error >= 0) {
    in.throttle = static_cast<float>(std::clamp(0.4 + 0.6 * error, 0.0, 1.0));
  } else if (error > -1.5) {
    in.throttle = static_cast<float>(std::clamp(0.4 + 0.25 * error, 0.0, 1.0));
  } else {
    in.brake = static_cast<float>(std::clamp(-0.2 * (error + 1.5), 0.0, 1.0));
  }
  return in;
}

}  // namespace redline
